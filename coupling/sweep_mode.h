#pragma once
/**
 * @file sweep_mode.h
 * @brief `sweep/mode`: how a sweep's points follow each other (docs/design.md section 5).
 */
#include "core/named_options.h"

#include <array>

namespace pdamp::coupling
{
  /** @brief `sweep/mode`. */
  enum class SweepMode
  {
    fresh, ///< every point starts anew from the settled fill (the paper's analysis)
    up,    ///< continuation in increasing frequency (the test's increasing sweep)
    down,  ///< continuation in decreasing frequency
    both   ///< up, then down, as two branches
  };

  /** @brief Keywords of SweepMode (core/named_options.h). */
  constexpr std::array<NamedOption<SweepMode>, 4> option_names(SweepMode)
  {
    return {{{SweepMode::fresh, "fresh"}, {SweepMode::up, "up"}, {SweepMode::down, "down"}, {SweepMode::both, "both"}}};
  }

  /** @brief Whether each point continues from the state its predecessor left. */
  constexpr bool is_continuation(const SweepMode mode) { return mode != SweepMode::fresh; }
} // namespace pdamp::coupling
