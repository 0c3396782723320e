#pragma once
/**
 * @file settle.h
 * @brief Settling of a fill under gravity in the cavity held at one pose.
 */
#include "core/cavity_boundary.h"
#include "dem/stepper.h"

namespace pdamp::dem
{
  /** @brief Outcome of settle(). */
  struct SettleResult
  {
    double        time_s;         ///< simulated settling time [s]
    double        kinetic_j;      ///< translational + rotational kinetic energy at the end [J]
    std::uint64_t steps;          ///< steps taken
  };

  /**
   * @brief Step with the cavity held at `motion` until `max_time` has passed, or earlier once the
   * kinetic energy falls below `kinetic_tolerance_j` (checked every 1000 steps; 0: never).
   * @param[in,out] stepper           the run
   * @param[in]     max_time          longest settling time [s]
   * @param[in]     kinetic_tolerance_j stop when the kinetic energy is below this [J]
   * @param[in]     motion            the cavity's (constant) state while settling
   */
  SettleResult settle(DemStepper& stepper, double max_time, double kinetic_tolerance_j = 0.0,
                      const pdamp::CavityMotion& motion = pdamp::CavityMotion{});
} // namespace pdamp::dem
