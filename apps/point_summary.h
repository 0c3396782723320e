#pragma once
/**
 * @file point_summary.h
 * @brief One frequency point as JSON and as results-file datasets (shared by run and sweep).
 */
#include "apps/json.h"
#include "apps/results_file.h"
#include "coupling/frequency_point.h"

#include <string>

namespace pdamp
{
  /** @brief The dissipation of the last window per drive cycle, by mechanism [J]. */
  JsonObject dissipation_json(const coupling::CoupledEnergies& per_cycle);

  /** @brief The summary keys of one point (`run --json`): frequency_hz ... energy_residual_j. */
  JsonObject point_summary(const coupling::PointResult& r);

  /** @brief The point's figures as scalar datasets in `group`. */
  void write_point(ResultsFile& results, const std::string& group, const coupling::PointResult& r);
} // namespace pdamp
