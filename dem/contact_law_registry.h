#pragma once
/**
 * @file contact_law_registry.h
 * @brief Run-time choice of the contact law: one table, keyword -> factory of the stepper
 * templated on that law (docs/code-structure.md section 2, like LAMMPS
 * gran_sub_mod_register.cpp): its name, its stepper, its measured step-accuracy envelope and its
 * help line. How to add a law: dem/README.md.
 */
#include "dem/particles.h"
#include "dem/step_envelopes.h"
#include "dem/stepper.h"

#include <memory>
#include <string>
#include <vector>

namespace pdamp::dem
{
  /** @brief Factory of a stepper for one law. */
  using StepperFactory = std::unique_ptr<DemStepper> (*)(Particles, const StepperSetup&);

  /** @brief One row of the registry. */
  struct ContactLawEntry
  {
    const char*    name;        ///< value of material/contact_law
    StepperFactory create;      ///< builds GranularStepper<Law>
    /// The law's measured step-accuracy envelope (step_envelopes.h), used by step_accuracy.h
    const StepEnvelope& (*step_envelope)(const MaterialParameters&);
    const char*    description; ///< one line for `pdamp params` / help strings
  };

  /** @brief All laws, the default (`olson`) first: the one list of their names. */
  const std::vector<ContactLawEntry>& contact_law_registry();

  /** @brief The registry's row named `name`, or nullptr. */
  const ContactLawEntry* find_contact_law(const std::string& name);

  /** @brief The laws' names joined by `separator` (e.g. "|" for the parameter-file pattern). */
  std::string contact_law_keywords(const char* separator);

  /** @brief Help text of `material/contact_law`: each name with its description. */
  std::string contact_law_help();

  /**
   * @brief Build the stepper of setup.material.contact_law.
   * @throws std::invalid_argument naming material/contact_law if the name is unknown, or any
   * material entry validate() rejects.
   */
  std::unique_ptr<DemStepper> make_stepper(Particles particles, const StepperSetup& setup);

  /**
   * @brief DemStepper::collision_time of the stepper make_stepper(fill, setup) would build,
   * without building it: the law's shortest elastic Hertz time of the fill's smallest sphere
   * (the first of the smallest) at `speed`, from a stepper of that sphere alone [s]. What a
   * step is chosen from before the fill's own stepper is built with that step.
   * @throws std::invalid_argument for an empty fill, or as make_stepper()
   */
  double smallest_sphere_collision_time(const Particles& fill, const StepperSetup& setup, double speed);
} // namespace pdamp::dem
