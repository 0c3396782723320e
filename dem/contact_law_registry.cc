#include "dem/contact_law_registry.h"

#include "dem/granular_stepper.h"
#include "core/invalid_parameter.h"

namespace pdamp::dem
{
  namespace
  {
    template <class Law>
    std::unique_ptr<DemStepper> create(Particles particles, const StepperSetup& setup)
    {
      return std::make_unique<GranularStepper<Law>>(std::move(particles), setup);
    }
  } // namespace

  const std::vector<ContactLawEntry>& contact_law_registry()
  {
    static const std::vector<ContactLawEntry> table = {
      {"olson", &create<OlsonLaw>,
       "Lee-Radok viscoelastic Hertz (Olson 2003 eqs. 11-12) + Coulomb sliding (eq. 13)"},
      {"hertz-mindlin", &create<HertzMindlinLaw>,
       "Hertz + Tsuji damping from restitution + Mindlin spring with Coulomb limit (peers' law)"},
    };
    return table;
  }

  std::unique_ptr<DemStepper> make_stepper(Particles particles, const StepperSetup& setup)
  {
    setup.material.validate();
    for (const ContactLawEntry& e : contact_law_registry())
      if (setup.material.contact_law == e.name)
        return e.create(std::move(particles), setup);
    pdamp::reject_parameter("material/contact_law", setup.material.contact_law, "unknown contact law");
  }
} // namespace pdamp::dem
