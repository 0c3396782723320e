#pragma once
/**
 * @file step_check_results.h
 * @brief The runs of a sweep's step check (coupling/step_check.h) as they finish: packed for a
 * message to rank 0 like the sweep's points (a different mark), and written beside them as
 * `sweep/step_check/...` (docs/reference/commands.md, sweep), in the JSON summary and the table.
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "coupling/step_check.h"

#include <optional>
#include <ostream>
#include <vector>

namespace pdamp
{
  /** @brief A sweep's step check: its targets, its runs and the results finished so far. */
  class StepCheckResults
  {
  public:
    /**
     * @brief Plan the check (every rank, the same targets).
     * @param[in] targets     the points to check (coupling::step_check_targets)
     * @param[in] plan        the sweep's plan
     * @param[in] points      the sweep's results by plan index as this rank holds them: a fresh
     *                        curve's point stands for its first full-step fill (rank 0 holds every one)
     * @param[in] dt, dt_half the two steps [s]
     * @param[in] run_length  each run's fixed length (coupling::step_check_run_length) [s]; 0:
     *                        the runs stop as the points do, and a curve's point can be one
     */
    void plan(std::vector<coupling::StepCheckTarget> targets, const std::vector<coupling::SweepPoint>& plan,
              const std::vector<std::optional<coupling::PointResult>>& points, double dt, double dt_half,
              double run_length);
    /** @brief Each run's fixed length [s]; 0: the points' rule. */
    double run_length() const { return run_length_; }

    bool empty() const { return targets_.empty(); }
    const std::vector<coupling::StepCheckTarget>& targets() const { return targets_; }
    const std::vector<coupling::StepCheckRun>&    runs() const { return runs_; }
    /** @brief Runs finished (and the curve's points that stand for one). */
    std::size_t n_done() const;

    /** @brief Record run u (by this rank). */
    void set(std::size_t u, const coupling::PointResult& r);
    /** @brief Run u's index and result as numbers, marked as a step-check run. */
    std::vector<double> packed(std::size_t u) const;
    /** @brief Whether numbers are what packed() makes (else they are a sweep point). */
    static bool is_packed_run(const std::vector<double>& numbers);
    /** @brief Record the run packed() packed; throws std::invalid_argument for others. */
    void set_packed(const std::vector<double>& numbers);

    /** @brief The targets as numbers (rank 0 to the others), and back. */
    static std::vector<double>                    pack_targets(const std::vector<coupling::StepCheckTarget>& t);
    static std::vector<coupling::StepCheckTarget> unpack_targets(const std::vector<double>& numbers);

    /** @brief The checks whose runs have all finished, with their differences. */
    std::vector<coupling::StepCheck> complete() const;

    /** @brief `sweep/step_check/...` (nothing when no check has completed). */
    void write(ResultsFile& f) const;
    /** @brief One line per completed check. */
    void print(std::ostream& out) const;
    /** @brief The JSON keys step_check_* (nothing when no check has completed). */
    void add_to(JsonObject& summary) const;

  private:
    /// Target t's check, once all its runs have finished.
    std::optional<coupling::StepCheck> check(std::size_t t) const;

    std::vector<coupling::StepCheckTarget> targets_;
    std::vector<coupling::StepCheckRun>    runs_;
    double                                 dt_ = 0.0, dt_half_ = 0.0;
    double                                 run_length_ = 0.0; ///< [s]; 0: the points' rule
    /// per target, per fill: the runs at the full step and at half of it
    std::vector<std::vector<std::optional<coupling::PointResult>>> full_, half_;
    std::vector<bool> from_curve_; ///< per target: the first full-step fill is the curve's point
  };
} // namespace pdamp
