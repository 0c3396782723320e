#pragma once
/**
 * @file sweep_results.h
 * @brief The points of a sweep as they finish: packed into numbers for a message from the rank
 * that computed one to rank 0, written to the results file as they arrive (so an interrupted
 * sweep keeps what it finished), and summarised as JSON, with the sweep's step check beside them. The plan grows by rounds
 * (coupling/sweep_rounds.h); its points travel as numbers too, from rank 0 to the others.
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "apps/output/step_check_results.h"
#include "coupling/frequency_point.h"
#include "coupling/step_choice.h"
#include "coupling/sweep_plan.h"
#include "coupling/sweep_rounds.h"
#include "fem/modal_truncation.h"

#include <optional>
#include <ostream>
#include <cstdint>
#include <string>
#include <vector>

namespace pdamp
{
  /** @brief The sweep's plan and the results of the points finished so far. */
  class SweepResults
  {
  public:
    explicit SweepResults(std::vector<coupling::SweepPoint> plan);

    const std::vector<coupling::SweepPoint>& plan() const { return plan_; }
    std::size_t n_done() const;

    /** @brief Contacts that closed too fast for the step, summed over the finished points. */
    std::uint64_t under_resolved_contacts() const;
    /** @brief Point k's result, empty while it has not finished. */
    const std::optional<coupling::PointResult>& result(const std::size_t k) const { return done_[k]; }

    /** @brief Append the points of a new round to the plan. */
    void extend(const std::vector<coupling::SweepPoint>& added);
    /** @brief The plan's points from index `from` on as numbers, for extend_packed(). */
    std::vector<double> packed_plan(std::size_t from = 0) const;
    /** @brief Append the points packed_plan() packed; throws std::invalid_argument for others. */
    void extend_packed(const std::vector<double>& numbers);

    /** @brief What the finished points give the rounds (every point must have finished). */
    std::vector<coupling::PointOutcome> outcomes() const;

    /** @brief Record point k (by this rank). */
    void set(std::size_t k, const coupling::PointResult& r);

    /** @brief Point k's index and result as numbers (k must have finished), for set_packed(). */
    std::vector<double> packed(std::size_t k) const;

    /**
     * @brief Record the point packed() packed (computed on another rank).
     * @return its index in the plan
     * @throws std::invalid_argument for numbers packed() did not make for this plan
     */
    std::size_t set_packed(const std::vector<double>& numbers);

    /**
     * @brief Write the finished points, in plan order, as datasets `sweep/...` with units, and
     * each curve's peak as `sweep/peaks/...`, the step the points ran at as `sweep/step/...`
     * (write_step_choice) and, for a modal structure, the modes it kept as `sweep/modes/`
     * (`modes`, the most any frequency kept, and its `predicted_truncation_error`), to `path`
     * (via `path.part` and a rename, so the file on disk is always complete).
     */
    void write(const std::string& path, const RunRecord& record, const std::string& model, double tip_force,
               const coupling::StepChoice& step, const std::optional<fem::ModeChoice>& modes) const;

    /** @brief The finished points as a text table, then each curve's peak. */
    void print_table(std::ostream& out) const;

    /** @brief Summary: the finished points' arrays and each curve's peak. */
    JsonObject summary() const;

    /** @brief The step check (`--check-step`), written, printed and summarised with the points. */
    StepCheckResults&       step_checks() { return step_checks_; }
    const StepCheckResults& step_checks() const { return step_checks_; }

  private:
    std::vector<coupling::SweepPoint>                  plan_;
    std::vector<std::optional<coupling::PointResult>> done_;
    StepCheckResults                                   step_checks_;
  };
} // namespace pdamp
