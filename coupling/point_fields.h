#pragma once
/**
 * @file point_fields.h
 * @brief What a frequency point reports, listed once: each field of PointResult with its
 * dataset name, JSON key, unit and help, and how to read and write it. Packing between MPI ranks,
 * the HDF5 datasets of `run` and `sweep` (with units), their JSON keys and the sweep's table are all built from
 * this list (apps/output/point_summary.h, apps/output/sweep_results.h), so a field added
 * here reaches every output and one left out reaches none (as core/state_archive.h lists each
 * class's members once for both directions of a checkpoint).
 */
#include "coupling/frequency_point.h"

#include <vector>

namespace pdamp::coupling
{
  /** @brief How a field's value is stored and shown. */
  enum class FieldKind
  {
    real,  ///< a double
    count, ///< a whole number (exact in a double below 2^53); JSON prints it as one
    flag,  ///< 0 or 1; JSON true or false, HDF5 integers
    start, ///< a PointStart code; JSON its keyword (arrays: the code), HDF5 integers
    regime, ///< a PointRegime code; likewise
    fill_model ///< a PointFill code; likewise
  };

  /** @brief A field's column in the sweep's table on stdout (apps/output/sweep_results.h). */
  struct TableColumn
  {
    const char* heading = nullptr; ///< nullptr: not in the table
    const char* format  = nullptr; ///< printf format of a real or count; flags print yes / no, codes their keyword
    int         width   = 0;       ///< at least the heading's; numbers right-aligned, words left-aligned
  };

  /** @brief One field of a point's result. */
  struct PointField
  {
    /// dataset name (`sweep/<name>`, `summary/<name>` of `run`); nullptr: packed, not reported
    const char* dataset;
    /// JSON key; `a/b` is key b of the object a; nullptr: not in JSON
    const char* json;
    const char* unit; ///< SI unit; `1` for pure numbers
    const char* help; ///< one line for the command reference
    FieldKind   kind;
    double (*get)(const PointResult&);
    /// nullptr: derived from the packed fields (an energy balance), so not packed itself
    void (*set)(PointResult&, double);
    TableColumn table = {}; ///< the few a reader scans a sweep by; none for the rest
  };

  /** @brief Every field, in packing and output order. */
  const std::vector<PointField>& point_fields();

  /** @brief The fields that travel between ranks (those with a `set`), in order. */
  std::vector<double> pack_point(const PointResult& r);

  /**
   * @brief The inverse of pack_point().
   * @throws std::invalid_argument if `numbers` does not hold one value per packed field
   */
  PointResult unpack_point(const std::vector<double>& numbers);
} // namespace pdamp::coupling
