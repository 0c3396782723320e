#pragma once
/**
 * @file answer_error.h
 * @brief What the DEM step does to a run's answer, before the run: the model `time/dt = auto`
 * picks its step from and a fixed step is warned by (coupling/step_choice.h).
 *
 * An answer (a coupled point's tip amplitude, a shaken cavity's dissipated power) is made of
 * many impacts, and most of them are far slower than the fastest one a scene can produce
 * (dem/impact_bound.h): the measured closings of the coupled points stay below 0.45 m/s where the
 * bound is 2-4.5 m/s (docs/speed-accuracy, part g). The model therefore reads the per-impact error
 * envelope (dem/step_accuracy.h) at the typical impact, not the fastest, and scales it by how
 * much of a change of the energy lost per impact reaches the answer:
 *
 *     predicted answer error = sensitivity(answer, N) x predicted_impact_error(t_c(v_typ) / dt)
 *
 * with v_typ = 2 x the cavity's velocity amplitude, t_c the law's elastic Hertz time
 * (DemStepper::collision_time) and N the fill's sphere count. The sensitivities are bounds
 * measured on the work-precision charts of the answers themselves (docs/speed-accuracy/README.md,
 * parts b and g). The tip amplitude's falls with N: one sphere's restitution is the damper's
 * loss, while a bed of many spheres collapses inelastically whatever each impact loses (the
 * fill's momentum exchange sets the answer).
 */
#include "dem/parameters.h"

#include <cstddef>
#include <string>

namespace pdamp::coupling
{
  /** @brief What a run reports, whose error from the step time/accuracy bounds. */
  enum class ReportedAnswer
  {
    tip_amplitude,   ///< a coupled point (`run`, `sweep`, `compare`, `validate`)
    dissipated_power ///< the shaken cavity (`shake`, `characterize`: power, apparent mass and loss factor)
  };

  /** @brief "tip amplitude" or "dissipated power", for messages. */
  std::string answer_name(ReportedAnswer answer);

  /**
   * @brief The typical, power-carrying impact of a fill on walls moving at `cavity_speed`: 2 x
   * that speed, a sphere leaving the wall at one extreme of its velocity and meeting it at the
   * other (the impacts a bouncing fill exchanges its momentum by) [m/s].
   */
  double typical_impact_speed(double cavity_speed);

  /**
   * @brief The measured bound of the relative change of the answer per relative error of the
   * energy lost per typical impact, for a fill of `spheres` spheres [-]: the tip amplitude's
   * measured at 1, 64 and 512 spheres, interpolated log-log in the count between them and held
   * beyond; the dissipated power's the largest of its measured fills.
   */
  double answer_sensitivity(ReportedAnswer answer, std::size_t spheres);

  /**
   * @brief The predicted relative error of the answer at `typical_steps` = t_c(v_typ) / dt [-], at
   * most 1.
   */
  double predicted_answer_error(const dem::MaterialParameters& material, ReportedAnswer answer, std::size_t spheres,
                                double typical_steps);

  /**
   * @brief The largest step whose predicted_answer_error() is at most `accuracy`; infinity when
   * the answer does not bound the step (its sensitivity times the envelope's largest error, 1,
   * is within `accuracy`).
   * @param[in] typical_collision_time t_c at typical_impact_speed() [s]
   * @param[in] accuracy               relative error of the answer, in (0, 1)
   */
  double answer_step(const dem::MaterialParameters& material, ReportedAnswer answer, std::size_t spheres,
                     double typical_collision_time, double accuracy);

  /// `time/dt = auto` resolves the fastest contact the scene can produce in at least this many
  /// times the steps a fixed step is refused below (dem::min_steps_per_contact): the same margin
  /// the per-impact envelope carries for scenes between the measured ones, so that auto never sits
  /// on the refusal's edge.
  inline constexpr double auto_stability_margin = 1.25;
} // namespace pdamp::coupling
