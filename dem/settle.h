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
    /// stop earlier once the kinetic energy has stayed below this for quiet_time (checked every
    /// 100 steps; 0: never) [J]. One low value is not enough: a bouncing sphere passes through
    /// nearly zero kinetic energy at every apex.
    double              kinetic_tolerance_j = 0.0;
    double              min_duration        = 0.0;  ///< no early stop before this time [s]
    /// how long the kinetic energy must stay below the tolerance [s]: 20 ms is the period of a
    /// 0.5 mm bounce, whose kinetic energy is 1e5 x the at-rest limit of 1e-6 m g d (1.59 mm)
    double quiet_time = 0.02;
    pdamp::CavityMotion motion; ///< the cavity's (constant) state while settling
    /** Called after every step (e.g. to sample a series); may be empty. */
    std::function<void()> after_step;
  };

  /**
   * @brief Step with the cavity held at `options.motion` for round(duration / dt) steps, or
   * fewer once the kinetic energy has stayed below the tolerance for quiet_time (and
   * min_duration has passed).
   * @param[in,out] stepper the run
   * @param[in]     options duration, early stop, pose
   * @throws std::invalid_argument naming `time/settle` for a negative or non-finite duration
   */
  SettleResult settle(DemStepper& stepper, const SettleOptions& options);
} // namespace pdamp::dem
