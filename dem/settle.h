#pragma once
/**
 * @file settle.h
 * @brief Settling of a fill under gravity in the cavity held at one pose: the one settling
 * routine of every run (frequency points, shake, tests).
 */
#include "core/cavity_boundary.h"
#include "dem/stepper.h"

#include <cstdint>
#include <functional>

namespace pdamp::dem
{
  /** @brief Outcome of settle(). */
  struct SettleResult
  {
    double        time_s;    ///< simulated settling time [s]
    double        kinetic_j; ///< translational + rotational kinetic energy at the end [J]
    std::uint64_t steps;     ///< steps taken
  };

  /** @brief How long and how settle() runs. */
  struct SettleOptions
  {
    double duration = 0.0; ///< longest settling time [s]: round(duration / dt) steps
    /// stop earlier once the kinetic energy is below this (checked every 1000 steps; 0: never) [J]
    double              kinetic_tolerance_j = 0.0;
    pdamp::CavityMotion motion; ///< the cavity's (constant) state while settling
    /** Called after every step (e.g. to sample a series); may be empty. */
    std::function<void()> after_step;
  };

  /**
   * @brief Step with the cavity held at `options.motion` for round(duration / dt) steps, or
   * fewer once the kinetic energy is below the tolerance.
   * @param[in,out] stepper the run
   * @param[in]     options duration, early stop, pose
   * @throws std::invalid_argument naming `time/settle` for a negative or non-finite duration
   */
  SettleResult settle(DemStepper& stepper, const SettleOptions& options);
} // namespace pdamp::dem
