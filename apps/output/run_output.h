#pragma once
/**
 * @file run_output.h
 * @brief What `pdamp run` reports of its point (docs/reference/commands.md): the JSON summary,
 * the point's fields (apps/output/point_summary.h) with the case's resolution and what the
 * impact bound held against, and the line on stdout.
 */
#include "apps/output/json.h"
#include "coupling/damped_structure.h"
#include "coupling/frequency_point.h"

namespace pdamp
{
  /** @brief The JSON summary of one point of `coupled`. */
  JsonObject run_summary(const coupling::PointResult& r, const coupling::DampedStructure& coupled);

  /** @brief One line on stdout. */
  void print_run(const coupling::PointResult& r, const coupling::DampedStructure& coupled);
} // namespace pdamp
