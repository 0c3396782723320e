#pragma once
/**
 * @file point_summary.h
 * @brief One frequency point as JSON and as results-file datasets (`run`), and a sweep's points
 * as JSON arrays and datasets (`sweep`): both from the one field list of coupling/point_fields.h.
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "coupling/frequency_point.h"

#include <string>
#include <vector>

namespace pdamp
{
  /** @brief The summary keys of one point (`run --json`), every field with a JSON key. */
  JsonObject point_summary(const coupling::PointResult& r);

  /** @brief The point's fields with a dataset name as scalar datasets in `group`, with units. */
  void write_point(ResultsFile& results, const std::string& group, const coupling::PointResult& r);

  /** @brief The points' fields with a JSON key as arrays (codes and flags as numbers), added to `j`. */
  void add_point_arrays(JsonObject& j, const std::vector<coupling::PointResult>& points);

  /** @brief The points' fields with a dataset name as datasets `group/<name>`, with units. */
  void write_point_arrays(ResultsFile& results, const std::string& group,
                          const std::vector<coupling::PointResult>& points);
} // namespace pdamp
