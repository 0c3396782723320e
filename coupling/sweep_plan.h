#pragma once
/**
 * @file sweep_plan.h
 * @brief The stepped-sine sweep of docs/design.md section 5 as a list of points and branches.
 *
 * A branch is a run of points that must be computed in order on one structure + fill, each
 * starting from the state the previous one left (continuation): `up` is one ascending branch,
 * `down` one descending branch, `both` the two. `fresh` (the paper: a new settled fill at every
 * frequency) makes each point its own branch, so its points are independent and their order
 * does not matter. Under MPI a branch is the unit of work a rank takes from the sweep's queue
 * (apps/work_queue.h), so a rank's work is whole branches and every point is computed exactly as
 * a serial run computes it.
 */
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
  };

  /**
   * @brief The points of a sweep in output order (branch by branch).
   * @param[in] frequencies the list of sweep/frequencies (any order; up/down sort it)
   * @param[in] mode        `fresh`, `up`, `down` or `both`
   * @throws std::invalid_argument for another mode or an empty list
   */
  std::vector<SweepPoint> plan_sweep(const std::vector<double>& frequencies, const std::string& mode);

  /**
   * @brief Indices into the plan of each branch's points, branch by branch, each branch's points
   * in the order they must be computed.
   */
  std::vector<std::vector<std::size_t>> points_by_branch(const std::vector<SweepPoint>& plan);
} // namespace pdamp::coupling
