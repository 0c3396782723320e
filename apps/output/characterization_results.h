#pragma once
/**
 * @file characterization_results.h
 * @brief The cells of `pdamp characterize` as they finish: one field list (name, unit, help) for
 * packing a cell between ranks, the HDF5 datasets `characterize/<name>` and the JSON keys; each
 * cell's fills combined into its ensemble (coupling/fill_characterization.h); written to the
 * results file as they arrive.
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "coupling/fill_characterization.h"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace pdamp
{
  /** @brief One field of a cell's estimate. */
  struct CellField
  {
    const char* name; ///< dataset `characterize/<name>` and JSON key
    const char* unit; ///< SI; `1` for pure numbers
    const char* help;
    double (*get)(const coupling::CellEstimate&);
    void (*set)(coupling::CellEstimate&, double); ///< nullptr: derived, not packed
  };

  /** @brief Every field, in packing and output order. */
  const std::vector<CellField>& cell_fields();

  /** @brief The grid's jobs (every cell, start and fill) and the estimates finished so far. */
  class CharacterizationResults
  {
  public:
    explicit CharacterizationResults(std::vector<coupling::CharacterizationCell> plan);

    /** @brief The jobs of a case's `characterize` section: Gamma x frequency x start x fill. */
    static std::vector<coupling::CharacterizationCell> plan_of(const coupling::CharacterizeParameters& c);

    const std::vector<coupling::CharacterizationCell>& plan() const { return plan_; }
    std::size_t n_done() const;
    const std::optional<coupling::CellEstimate>& result(std::size_t k) const { return done_[k]; }

    void set(std::size_t k, const coupling::CellEstimate& e);
    /** @brief Job k's index and estimate as numbers (k must have finished). */
    std::vector<double> packed(std::size_t k) const;
    /** @brief Record what packed() packed; returns its index; throws std::invalid_argument for
     * numbers packed() did not make for this plan. */
    std::size_t set_packed(const std::vector<double>& numbers);
    /** @brief The plan as numbers, and back (a restart's). */
    std::vector<double> packed_plan() const;
    static std::vector<coupling::CharacterizationCell> unpack_plan(const std::vector<double>& numbers);

    /** @brief Every cell with at least one finished fill: its fills' ensemble, in plan order. */
    std::vector<coupling::CellEstimate> cells() const;

    /** @brief Contacts closed too fast for the step, over the finished jobs. */
    std::uint64_t under_resolved_contacts() const;

    /** @brief The results file (atomically: written beside it, then renamed). */
    void write(const std::string& path, const RunRecord& record) const;
    /** @brief The cells' fields as JSON arrays, and counts. */
    JsonObject summary() const;
    /** @brief One line per cell on stdout. */
    void print_table(std::ostream& out) const;

  private:
    std::vector<coupling::CharacterizationCell>        plan_;
    std::vector<std::optional<coupling::CellEstimate>> done_;
  };
} // namespace pdamp
