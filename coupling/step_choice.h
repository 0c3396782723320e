#pragma once
/**
 * @file step_choice.h
 * @brief The DEM step of a command's scene, fixed or `time/dt = auto`, before any work starts:
 * refused (exit 2) when the fastest contact the scene can produce gets fewer than 3 steps
 * (dem/step_accuracy.h, where the integration creates energy); chosen by auto, and a fixed step
 * warned of, by the predicted error of the run's answer (coupling/answer_error.h, time/accuracy);
 * recorded in the results (apps/output/case_resolution.h).
 */
#include "coupling/answer_error.h"
#include "coupling/case_parameters.h"
#include "dem/impact_bound.h"
#include "dem/particles.h"
#include "dem/stepper.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pdamp::coupling
{
  /** @brief The step a run takes and how well it resolves the scene's contacts. */
  struct StepChoice
  {
    double dt               = 0.0;   ///< DEM step [s]
    bool   automatic        = false; ///< chosen by time/dt = auto
    bool   has_contacts     = false; ///< false without a simulated fill: nothing below is set
    double cavity_speed     = 0.0;   ///< largest velocity amplitude of a wall point the bound assumes [m/s]
    dem::ImpactSpeeds impacts;       ///< the fastest wall and pair contacts (dem::largest_impact_speeds) [m/s]
    double impact_speed     = 0.0;   ///< the faster of the two [m/s]
    double collision_time   = 0.0;   ///< the law's elastic Hertz time at it, smallest sphere, shorter of pair and wall [s]
    double steps_per_contact = 0.0;  ///< collision_time / dt [-]
    double predicted_error  = 0.0;   ///< of the energy lost by the fastest impact (dem::predicted_impact_error) [-]
    ReportedAnswer answer   = ReportedAnswer::tip_amplitude; ///< what the run reports
    double typical_impact_speed  = 0.0; ///< typical_impact_speed(cavity_speed) [m/s]
    double typical_steps_per_contact = 0.0; ///< the law's elastic Hertz time at it, smallest sphere, / dt [-]
    double predicted_typical_impact_error = 0.0; ///< of the energy lost by the typical impact [-]
    double predicted_answer_error = 0.0; ///< coupling::predicted_answer_error at typical_steps_per_contact [-]
    double auto_dt          = 0.0;   ///< the step time/dt = auto takes (before the structure's bound) [s]
    /// what set the automatic step: "answer" (time/accuracy), "stability" (the fastest contact)
    /// or, for auto, "structure" (its stable step)
    std::string auto_limit;
  };

  /**
   * @brief The fastest contacts a fill can close over the cavity motions of a run (one per drive
   * frequency): dem::largest_impact_speeds for each, the larger wall and pair speeds kept, from
   * the law's wall restitution of the fill's own smallest and largest sphere and the free gap
   * over its smallest.
   * @param[in] p       the case (material, cavity height)
   * @param[in] fill    the fill as it will run (start files may differ from particles/diameter)
   * @param[in] motions the cavity's motion at each of the run's frequencies
   * @throws UsageError for a fill without spheres
   */
  dem::ImpactSpeeds fastest_impacts(const CaseParameters& p, const dem::Particles& fill,
                                    const std::vector<dem::CavityShaking>& motions);

  /**
   * @brief Choose (time/dt = auto) or check (fixed) the DEM step of a scene with a fill. Auto
   * takes the smaller of answer_step() for time/accuracy and the step that
   * resolves the fastest contact in auto_stability_margin x 3 steps, then the structure's bound.
   * @param[in] p            the case (material, time/dt, time/accuracy, cavity, particles)
   * @param[in] fill         the fill as it will run
   * @param[in] setup        its stepper's setup as it will run, but for the step (not read)
   * @param[in] impacts      the fastest contacts the scene can close (fastest_impacts) [m/s]
   * @param[in] cavity_speed largest velocity amplitude of a wall point they assume; sets the typical impact [m/s]
   * @param[in] largest_step the most the step may be (the structure's stable step; inf for none) [s]
   * @param[in] answer       what the run reports
   * @throws UsageError for a fixed step that resolves the fastest contact in fewer than 3 steps,
   *         or impacts that cannot be bounded (a restitution near 1)
   */
  StepChoice choose_step(const CaseParameters& p, const dem::Particles& fill, const dem::StepperSetup& setup,
                         const dem::ImpactSpeeds& impacts, double cavity_speed, double largest_step,
                         ReportedAnswer answer);

  /** @brief A scene without a simulated fill: time/dt, or the scene default for auto. */
  StepChoice step_without_contacts(const CaseParameters& p);

  /** @brief The free height a sphere of the fill can fall through: cavity height - its smallest
   * diameter [m]. */
  double fall_gap(const CaseParameters& p, const dem::Particles& fill);

  /** @brief One warning line on stderr when the answer's predicted error exceeds time/accuracy. */
  void warn_if_coarse(const StepChoice& c, const CaseParameters& p);

  /** @brief One warning line on stderr when contacts closed faster than the step resolves. */
  void warn_if_under_resolved(std::uint64_t n_fast_closings, double dt, bool quiet);
} // namespace pdamp::coupling
