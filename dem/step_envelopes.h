#pragma once
/**
 * @file step_envelopes.h
 * @brief The measured step-accuracy envelopes of the contact laws: the worst relative error of
 * the energy lost per impact (1 - e^2) at n or more steps per contact, one column of the
 * contact-law registry (contact_law_registry.h), read by step_accuracy.h. A new law measures its
 * own with `scripts/speed_accuracy.py --parts a` (docs/speed-accuracy/impacts.md) and names it
 * in its registry row: no law borrows another's.
 */
#include "dem/parameters.h"

#include <array>

namespace pdamp::dem
{
  /// Steps per contact t_c / dt at which every envelope is tabulated.
  inline constexpr std::array<double, 17> envelope_steps = {3, 4, 5, 6, 8, 10, 13, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128};

  /** @brief Worst relative error of 1 - e^2 at envelope_steps[k] or more steps per contact. */
  struct StepEnvelope
  {
    std::array<double, envelope_steps.size()> error;
  };

  /// `olson`: the envelope of the chosen increment (material/olson_increment).
  const StepEnvelope& olson_step_envelope(const MaterialParameters& material);

  /// `hertz-mindlin`.
  const StepEnvelope& hertz_mindlin_step_envelope(const MaterialParameters& material);
} // namespace pdamp::dem
