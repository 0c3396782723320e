// The two instantiations of the templated stepper: one per row of the contact-law registry.
#include "dem/granular_stepper_impl.h"

namespace pdamp::dem
{
  template class GranularStepper<OlsonLaw>;
  template class GranularStepper<HertzMindlinLaw>;
} // namespace pdamp::dem
