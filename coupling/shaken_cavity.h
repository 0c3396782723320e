#pragma once
/**
 * @file shaken_cavity.h
 * @brief The cavity alone on a prescribed vertical motion z(t) (`pdamp shake`, dem/shake.h),
 * assembled from a case as the damped structure is (coupling/damped_structure.h): the fill,
 * its stepper's setup and the step, chosen or checked once against the fastest impact the
 * motion can produce.
 */
#include "coupling/case_parameters.h"
#include "coupling/step_choice.h"
#include "dem/particles.h"
#include "dem/shake.h"

namespace pdamp::coupling
{
  /** @brief What dem::run_shake() takes, and the step it was given. */
  struct ShakenCavity
  {
    dem::ShakeSetup setup; ///< shake, stepper (material, inside size, step, skin), settling time
    dem::Particles  fill;  ///< in the cavity frame
    StepChoice      step;
  };

  /**
   * @brief The shaken cavity of a case: its `shake` section, the fill (coupling/case_fill.h),
   * the step (coupling/step_choice.h; the scene default for auto without spheres).
   * @throws UsageError for a bad fill or a step that cannot resolve its contacts, before any work
   */
  ShakenCavity assemble_shaken_cavity(const CaseParameters& p);
} // namespace pdamp::coupling
