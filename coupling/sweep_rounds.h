#pragma once
/**
 * @file sweep_rounds.h
 * @brief What each further round of a sweep adds once the points it has are finished
 * (docs/design.md section 5):
 * - fresh sweeps: where the first two starts of a frequency (steady and rest by default) end on
 *   different outcomes, one thrown start there (coupling/point_start.h), so that a point with
 *   two branches is seen from a third start; and the refinement of the curve of each start
 *   (coupling/sweep_refinement.h), every new frequency run from every start;
 * - continuation sweeps: the refinement of each branch's curve, each new point continuing from
 *   the state of the branch's point just before it in the branch's direction (its predecessor),
 *   so that an increasing sweep's jump is bracketed as an increasing sweep meets it.
 * Two points at one frequency have the same outcome when the fill does the same (riding along
 * or bouncing) and their amplitudes agree within three standard errors of their difference, or
 * within 1e-3 of the larger (the accuracy of a deterministic point, whose error is rounding).
 */
#include "coupling/point_regime.h"
#include "coupling/sweep_plan.h"
#include "coupling/sweep_refinement.h"

#include <vector>

namespace pdamp::coupling
{
  /** @brief What a finished point gives the rounds. */
  struct PointOutcome
  {
    double      amplitude = 0.0; ///< [m]
    double      error     = 0.0; ///< its standard error [m]
    PointRegime regime    = PointRegime::no_fill;
  };

  /** @brief Whether two points at one frequency ended on the same outcome (file comment). */
  bool same_outcome(const PointOutcome& a, const PointOutcome& b);

  /**
   * @brief The points of round `round` (round = 1 + the plan's last), none when the sweep is
   * resolved. Fresh points come as their own new branches, continued ones in their branch.
   * @param[in] plan     every point so far
   * @param[in] outcomes one per point of the plan, all finished
   * @param[in] starts   the starts of a fresh frequency (sweep/starts; only the first without a fill)
   * @param[in] rules    the refinement's thresholds
   */
  std::vector<SweepPoint> next_round(const std::vector<SweepPoint>& plan, const std::vector<PointOutcome>& outcomes,
                                     const std::vector<PointStart>& starts, const RefinementRules& rules,
                                     unsigned int round);

  /**
   * @brief Per point, the index of its outcome among the distinct outcomes at its frequency and
   * direction (0: that of the frequency's first point in the plan), for the tables and figures.
   */
  std::vector<unsigned int> outcome_indices(const std::vector<SweepPoint>& plan, const std::vector<PointOutcome>& outcomes);

  /**
   * @brief The points of each curve of a sweep: fresh points by start, continued ones by branch,
   * each sorted by frequency; curves in the order starts, then branches.
   */
  std::vector<std::vector<std::size_t>> sweep_curves(const std::vector<SweepPoint>& plan);
} // namespace pdamp::coupling
