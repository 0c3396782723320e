#include "apps/output/case_resolution.h"

#include "fem/structure_model.h"

#include <limits>
#include <vector>

namespace pdamp
{
  void add_step_choice(JsonObject& summary, const coupling::StepChoice& c)
  {
    const double none = std::numeric_limits<double>::quiet_NaN(); // null in JSON
    summary.add("dt_s", c.dt)
      .add("dt_auto", c.automatic)
      .add("predicted_dt_error", c.has_contacts ? c.predicted_error : none)
      .add("steps_per_contact", c.has_contacts ? c.steps_per_contact : none)
      .add("largest_impact_speed_m_s", c.has_contacts ? c.impact_speed : none)
      .add("largest_wall_impact_speed_m_s", c.has_contacts ? c.impacts.wall : none)
      .add("largest_pair_impact_speed_m_s", c.has_contacts ? c.impacts.pair : none)
      .add("cavity_speed_m_s", c.has_contacts ? c.cavity_speed : none)
      .add("typical_impact_speed_m_s", c.has_contacts ? c.typical_impact_speed : none)
      .add("typical_steps_per_contact", c.has_contacts ? c.typical_steps_per_contact : none)
      .add("predicted_typical_impact_error", c.has_contacts ? c.predicted_typical_impact_error : none)
      .add("predicted_answer_error", c.has_contacts ? c.predicted_answer_error : none)
      .add("dt_auto_limit", c.has_contacts ? c.auto_limit : std::string("none"));
  }

  void write_step_choice(ResultsFile& file, const std::string& group, const coupling::StepChoice& c)
  {
    file.write_scalar(group + "/dt", c.dt, "s");
    file.write_integers(group + "/dt_auto", {c.automatic ? 1 : 0}, "1");
    if (!c.has_contacts)
      return;
    file.write_scalar(group + "/steps_per_contact", c.steps_per_contact, "1");
    file.write_scalar(group + "/predicted_dt_error", c.predicted_error, "1");
    file.write_scalar(group + "/typical_steps_per_contact", c.typical_steps_per_contact, "1");
    file.write_scalar(group + "/predicted_answer_error", c.predicted_answer_error, "1");
    file.set_attribute(group, "auto_limit", c.auto_limit);
  }

  void add_resolution(JsonObject& summary, const coupling::DampedStructure& structure)
  {
    add_step_choice(summary, structure.step_choice());
    const bool            modal = fem::traits(structure.model()).modal;
    const double          none  = std::numeric_limits<double>::quiet_NaN(); // null in JSON
    const fem::ModeChoice most  = structure.mode_choice();
    std::vector<double>   by_frequency;
    for (const unsigned int k : structure.modes_by_frequency())
      by_frequency.push_back(static_cast<double>(k));
    summary.add("modes", modal ? static_cast<double>(most.modes) : none)
      .add("predicted_truncation_error", modal ? most.truncation_error : none)
      .add("modes_by_frequency", modal ? by_frequency : std::vector<double>{});
  }
} // namespace pdamp
