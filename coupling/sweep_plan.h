#pragma once
/**
 * @file sweep_plan.h
 * @brief The stepped-sine sweep of docs/design.md section 5 as a list of points and branches.
 *
 * A branch is a run of points that must be computed in order on one structure + fill, each
 * starting from the state the previous one left (continuation): `up` is one ascending branch,
 * `down` one descending branch, `both` the two. `fresh` (the paper: a new settled fill at every
 * frequency) makes each point its own branch, so its points are independent and their order
 * does not matter; each frequency is run from every start of `sweep/starts` (the linear steady
 * start and rest by default: a damper can have two branches at one frequency, and which one a
 * point lands on depends on its start), except without a simulated fill, where the structure is
 * linear and has one steady state. Under MPI a branch is the unit of work a rank takes from the
 * sweep's queue (apps/session/work_queue.h), so a rank's work is whole branches and every point is
 * computed exactly as a serial run computes it.
 *
 * Later rounds (coupling/sweep_rounds.h) add points: other starts where the first disagree, and
 * refinement of the grid. A refinement point of a continuation branch continues from the state
 * its `predecessor` left, the point of the branch just before it in the branch's direction.
 */
#include "coupling/point_start.h"
#include "coupling/sweep_mode.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pdamp::coupling
{
  /** @brief One point of a sweep. */
  struct SweepPoint
  {
    double       frequency = 0.0; ///< drive frequency [Hz]
    int          direction = 0;   ///< 0 fresh, +1 increasing, -1 decreasing sweep
    unsigned int branch    = 0;   ///< branch index; points of a branch run in order
    bool         fresh_start = true; ///< first point of its branch: settle a new fill
    PointStart   start       = PointStart::steady; ///< how a fresh point starts (continued otherwise)
    unsigned int round       = 0;  ///< 0: the grid; k: added by the k-th round of coupling/sweep_rounds.h
    /// the plan index of the point whose state a continued point starts from; -1 for a fresh
    /// point (a grid point of a branch continues from the previous one of its branch)
    std::int64_t predecessor = -1;
  };

  /**
   * @brief The points of a sweep's grid in output order (branch by branch).
   * @param[in] frequencies the list of sweep/frequencies (any order; up/down sort it)
   * @param[in] mode        sweep/mode
   * @param[in] starts      fresh points: the starts each frequency is run from (at least one);
   *                        continuation: the first's is the branches' first point's
   * @throws std::invalid_argument for an empty list or no start
   */
  std::vector<SweepPoint> plan_sweep(const std::vector<double>& frequencies, SweepMode mode,
                                     const std::vector<PointStart>& starts = {PointStart::steady});

  /**
   * @brief Indices into the plan of each branch's points, branch by branch, each branch's points
   * in the order they must be computed.
   */
  std::vector<std::vector<std::size_t>> points_by_branch(const std::vector<SweepPoint>& plan);
} // namespace pdamp::coupling
