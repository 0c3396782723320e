#pragma once
/**
 * @file modes_output.h
 * @brief What `pdamp modes` reports of a case's modes: the JSON summary, the table on stdout and
 * the results file's datasets (docs/reference/export.md), for the beam models (shapes at the
 * EB nodes) and the solid (each mode's class; its shapes on the mesh in a file of their own).
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "apps/setup/structure_builder.h"
#include "fem/modal_truncation.h"
#include "fem/stability_probe.h"

#include <optional>
#include <string>

namespace pdamp
{
  /** @brief A case's modes as `pdamp modes` found them. */
  struct ModesOutcome
  {
    CaseModes                                 report;
    fem::ModeChoice                           chosen; ///< K, and its truncation error for auto (NaN for a fixed K)
    std::optional<fem::StableStepMeasurement> probe;  ///< `--measure-stability`
    std::string                               shapes; ///< solid with -o: the stem of the shapes' files
  };

  /** @brief FILE.h5 -> FILE_shapes: the stem of a solid's mode-shape files beside the results file. */
  std::string shapes_stem(const std::string& results_path);

  /** @brief The JSON summary (docs/reference/commands.md, `modes`). */
  JsonObject modes_summary(const ModesOutcome& m);

  /** @brief The table of modes (and the measured stable step) on stdout. */
  void print_modes(const ModesOutcome& m);

  /** @brief The modes' datasets, with units; for the solid also the shapes' file's provenance. */
  void write_modes(ResultsFile& results, const ModesOutcome& m, const RunRecord& record);
} // namespace pdamp
