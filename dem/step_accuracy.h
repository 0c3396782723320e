#pragma once
/**
 * @file step_accuracy.h
 * @brief How well a DEM step resolves a scene's contacts (docs/speed-accuracy/README.md): the
 * steps the fastest contact a scene can produce gets (impact_bound.h), and the error of the energy
 * lost per impact (1 - e^2) that this many steps carries, read from the measured envelope of
 * chart (a). Used before any work to refuse a step that cannot resolve the contacts, to warn of
 * one that is coarse, and by `time/dt = auto`.
 */
#include "dem/parameters.h"

namespace pdamp::dem
{
  /// A contact resolved by fewer steps is not resolved at all (the refusal; the measured
  /// error at 3 steps per contact is 24-56 % of the energy lost, docs/speed-accuracy/impacts.md).
  inline constexpr double min_steps_per_contact = 3.0;

  /// Run-time guard: contacts that close faster than this many steps are counted and warned of
  /// (measured worst error 10-18 % of the energy lost per impact at 5 steps).
  inline constexpr double warn_steps_per_contact = 5.0;

  /**
   * @brief Worst measured relative error of the energy lost per impact at `steps` or more steps
   * per contact (t_c / dt, t_c the law's elastic Hertz estimate: DemStepper::collision_time),
   * over walls and pairs, 0.79-6.35 mm, 0.05-1 m/s, times a 1.25 margin for impacts between the
   * measured ones. Beyond the measured range the last decade's slope is extrapolated; below 3
   * steps it is 1 (unresolved).
   * @param[in] material the contact law (and olson's increment)
   * @param[in] steps    t_c / dt [-]
   */
  double predicted_impact_error(const MaterialParameters& material, double steps);

  /**
   * @brief The fewest steps per contact whose predicted_impact_error() is at most `accuracy`.
   * @param[in] accuracy relative error of the energy lost per impact, in (0, 1)
   */
  double steps_for_accuracy(const MaterialParameters& material, double accuracy);
} // namespace pdamp::dem
