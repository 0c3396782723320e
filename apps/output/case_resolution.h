#pragma once
/**
 * @file case_resolution.h
 * @brief The JSON keys of how finely a run resolves its case: the DEM step and how it resolves
 * the contacts, and the modes K each frequency keeps (docs/reference/commands.md).
 */
#include "apps/output/json.h"
#include "apps/output/results_file.h"
#include "coupling/damped_structure.h"
#include "coupling/step_choice.h"

namespace pdamp
{
  /** @brief The JSON keys dt_s, dt_auto, predicted_dt_error, steps_per_contact,
   * largest_impact_speed_m_s, largest_wall_impact_speed_m_s, largest_pair_impact_speed_m_s,
   * cavity_speed_m_s, typical_impact_speed_m_s, typical_steps_per_contact,
   * predicted_typical_impact_error, predicted_answer_error (null without a simulated fill) and
   * dt_auto_limit ("answer", "stability", "structure"; "none" without one). */
  void add_step_choice(JsonObject& summary, const coupling::StepChoice& c);

  /** @brief The same step in a results file, under `group`: `dt` [s], `dt_auto` (0/1) and, with a
   * simulated fill, `steps_per_contact`, `predicted_dt_error`, `typical_steps_per_contact`,
   * `predicted_answer_error` [1] and the attribute `auto_limit`, so that a file says what
   * error its step leaves (the validation table's error budget reads it). */
  void write_step_choice(ResultsFile& file, const std::string& group, const coupling::StepChoice& c);

  /** @brief The step's keys (add_step_choice), `modes` and `predicted_truncation_error` (as
   * DampedStructure::mode_choice(); both null for a model without modes to choose) and
   * `modes_by_frequency` (each frequency's K in the order given; empty then). */
  void add_resolution(JsonObject& summary, const coupling::DampedStructure& structure);
} // namespace pdamp
