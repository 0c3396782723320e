#pragma once
/**
 * @file step_check.h
 * @brief A sweep's check of its own step (`pdamp sweep --check-step`): each curve's peak point
 * and one flank point run again at half the DEM step, and what that changes in the tip
 * amplitude, with its standard error.
 *
 * The comparison is paired: at each checked point an ensemble of step_check_fills fills
 * (particles/seed, +1, +2: different placements, each settled) runs at the sweep's step and at
 * half of it from the same start, and the difference is the mean of the three per-fill
 * differences half - full. Pairing removes what the fills share (a riding bed's deterministic
 * answer, its start ringing) and leaves the step's effect and, for a bouncing fill, the chaos
 * of the two runs (which decorrelate after a few impacts). Its standard error is the larger of
 * the differences' own spread (sample standard deviation / sqrt 3: two degrees of freedom, so
 * itself uncertain by ~50 %) and what the runs' steady-state windows resolve (the root sum of
 * their standard errors / 3), so that three nearly equal differences cannot claim more than the
 * windows measured.
 *
 * The checked points: a curve's peak is its largest point; its flank point is, of the others,
 * the one whose amplitude is nearest the half-power level A_peak / sqrt 2, where the response
 * is most sensitive to damping (the steepest part of the resonance), however it carried the
 * fill: where `auto` carried it rigid, the fill rides along there, its answer does not depend on
 * the DEM step and the check's rigid runs (milliseconds) say so exactly. Preferring a simulated
 * point instead would check a neighbour of the peak wherever the flanks are rigid, which is
 * neither the flank nor cheap.
 * A fresh curve's points run from the curve's start; a continuation's from the steady start:
 * a continued point's state is its branch's history, which a run at another step cannot share
 * (the DEM state is the step's: its velocities lag by half a step), so the check measures the
 * step's effect at that frequency and level from the linear steady state. Each run at the full
 * step is therefore a run of its own too, beside the curve's point.
 * The runs stop as the points do (sweep/check_time = 0, the default), and a fresh curve's first
 * fill at the full step is then its own point, bit for bit (taken from the curve, not
 * repeated). A positive check_time makes every run last that one time (step_check_run_length),
 * so that the two runs of a pair average the same window: the pairing cancels what they share
 * (the steady start's ring-in, a riding bed's deterministic answer), and the difference settles
 * within a few seconds where a point needs its decay times, but a run caught in an excursion
 * is not run on (docs/step-check, run length). The runs
 * carry the fill as the checked point did (`particles/model` fixed to its DEM or rigid fill: a
 * steady start below particles/rigid_below would otherwise take the rigid fill for a point that
 * continued a bouncing one), and two targets at one frequency from one start (the increasing and
 * decreasing branches' common peak) share their runs.
 */
#include "coupling/frequency_point.h"
#include "coupling/sweep_plan.h"

#include <cstddef>
#include <vector>

namespace pdamp::coupling
{
  /// Fills in each step's ensemble.
  constexpr unsigned int step_check_fills = 3;

  /** @brief One point a step check runs again. */
  struct StepCheckTarget
  {
    unsigned int curve     = 0;     ///< the curve's index (coupling::sweep_curves of the plan)
    std::size_t  point     = 0;     ///< the checked point's index in the plan
    bool         peak      = false; ///< the curve's peak; else its flank point
    double       frequency = 0.0;   ///< [Hz]
    PointStart   start     = PointStart::steady; ///< the start every run of the check takes
    PointFill    fill_model = PointFill::dem;         ///< how the checked point carried the fill
  };

  /**
   * @brief The points to check: per curve its peak and, where the curve has another point, its
   * flank point (the file comment's rule), in curve order, peak first.
   * Fresh points of a start not in `starts` (the thrown points the rounds add where the
   * others disagree: a few frequencies, not a curve) are not checked.
   * @param[in] plan    the sweep's plan
   * @param[in] results one per point of the plan, all finished
   * @param[in] starts  the sweep's starts of a fresh frequency (as coupling::next_round)
   * @throws std::invalid_argument when the sizes differ
   */
  std::vector<StepCheckTarget> step_check_targets(const std::vector<SweepPoint>& plan,
                                                  const std::vector<PointResult>& results,
                                                  const std::vector<PointStart>& starts);

  /** @brief One run of a check: which target, at which step, which fill of the ensemble. */
  struct StepCheckRun
  {
    std::size_t  target = 0;     ///< index into the targets
    bool         half   = false; ///< at half the step; else at the sweep's step
    unsigned int fill   = 0;     ///< 0..step_check_fills-1: particles/seed + fill
  };

  /**
   * @brief The target whose runs stand for target t's: the first with its frequency, start and
   * fill model (t itself when none comes before it).
   */
  std::size_t step_check_source(const std::vector<StepCheckTarget>& targets, std::size_t t);

  /**
   * @brief The runs the targets need, in order: for each that is its own source, its full-step
   * fills, then its half-step ones, without the full-step first fill of a fresh curve's point
   * where the check's runs stop as the points do (the curve's point is then that run).
   * @param[in] runs_as_points the check's runs stop on the points' rule (sweep/check_time = 0);
   *                           else they run a fixed length, which no curve point shares
   */
  std::vector<StepCheckRun> step_check_runs(const std::vector<StepCheckTarget>& targets,
                                            const std::vector<SweepPoint>& plan, bool runs_as_points = true);

  /**
   * @brief How long each run of a check runs [s] (time/min = time/max for all of them, so that
   * a pair shares its window): sweep/check_time, or longer where the lowest checked frequency
   * needs it for the amplitude's estimate (batch_cycles x min_batches cycles after the first
   * quarter, fem/steady_state.h); 0 when check_time is 0 (the points' own rule).
   */
  double step_check_run_length(const std::vector<StepCheckTarget>& targets, double check_time,
                               unsigned int batch_cycles, unsigned int min_batches);

  /** @brief What halving the step changed in a point's tip amplitude. */
  struct StepDifference
  {
    double difference     = 0.0; ///< mean over the fills of A(dt/2) - A(dt) [m]
    double standard_error = 0.0; ///< its standard error (the file comment) [m]
    /// the differences' spread alone, sample standard deviation / sqrt n: the sharper estimate
    /// where the windows carry a ring-in the fills share (two degrees of freedom for 3 fills) [m]
    double spread_error = 0.0;
    double relative       = 0.0; ///< difference / mean A(dt) [-]
  };

  /**
   * @brief The paired difference of an ensemble at two steps.
   * @param[in] full the runs at the full step, one per fill
   * @param[in] half the runs at half the step, the same fills in the same order
   * @throws std::invalid_argument for ensembles of different or fewer than two sizes
   */
  StepDifference paired_step_difference(const std::vector<PointResult>& full, const std::vector<PointResult>& half);

  /** @brief A checked point: where, at which steps, its runs and their difference. */
  struct StepCheck
  {
    StepCheckTarget          target;
    double                   dt      = 0.0; ///< the sweep's step [s]
    double                   dt_half = 0.0; ///< [s]
    std::vector<PointResult> full, half;    ///< one per fill, in fill order
    StepDifference           difference;
  };
} // namespace pdamp::coupling
