#include "apps/output/shake_output.h"

#include "apps/output/case_resolution.h"

#include <iostream>

namespace pdamp
{
  JsonObject shake_summary(const dem::ShakeResult& r, const coupling::StepChoice& step)
  {
    JsonObject by_mechanism;
    by_mechanism.add("normal", r.power_by_mechanism_w.normal_w)
      .add("friction_particle_particle", r.power_by_mechanism_w.friction_pp_w)
      .add("friction_particle_wall", r.power_by_mechanism_w.friction_pw_w);
    JsonObject summary;
    summary.add("power_w", r.power_w)
      .add("power_by_mechanism_w", by_mechanism)
      .add("input_power_w", r.input_power_w)
      .add("wall_force_rms_n", r.wall_force_rms_n)
      .add("energy_residual_j", r.energy_residual_j)
      .add("n_particles", static_cast<unsigned long long>(r.n_particles))
      .add("steps", static_cast<unsigned long long>(r.steps))
      .add("neighbour_rebuilds", static_cast<unsigned long long>(r.n_rebuilds))
      .add("under_resolved_contacts", static_cast<unsigned long long>(r.n_fast_closings))
      .add("largest_wall_closing_speed_m_s", r.largest_closing.wall)
      .add("largest_pair_closing_speed_m_s", r.largest_closing.pair)
      .add("us_per_step", r.us_per_step);
    add_step_choice(summary, step);
    return summary;
  }

  void print_shake(const dem::ShakeResult& r, const coupling::CaseParameters& p)
  {
    std::cout << "shake " << r.n_particles << " spheres (" << p.material.contact_law << "), "
              << p.shake.frequency << " Hz: dissipated " << r.power_w * 1e3 << " mW (normal "
              << r.power_by_mechanism_w.normal_w * 1e3 << ", friction p-p "
              << r.power_by_mechanism_w.friction_pp_w * 1e3 << ", p-w "
              << r.power_by_mechanism_w.friction_pw_w * 1e3 << "), wall force rms " << r.wall_force_rms_n
              << " N, residual " << r.energy_residual_j << " J, " << r.steps << " steps at " << r.us_per_step
              << " us/step\n";
  }

  void write_shake_summary(ResultsFile& results, const dem::ShakeResult& r)
  {
    results.write_scalar("summary/power", r.power_w, "W");
    results.write_scalar("summary/power_normal", r.power_by_mechanism_w.normal_w, "W");
    results.write_scalar("summary/power_friction_pp", r.power_by_mechanism_w.friction_pp_w, "W");
    results.write_scalar("summary/power_friction_pw", r.power_by_mechanism_w.friction_pw_w, "W");
    results.write_scalar("summary/input_power", r.input_power_w, "W");
    results.write_scalar("summary/wall_force_rms", r.wall_force_rms_n, "N");
    results.write_scalar("summary/energy_residual", r.energy_residual_j, "J");
    results.write_scalar("summary/wall_time_per_step", 1e-6 * r.us_per_step, "s"); // SI, as every dataset
  }
} // namespace pdamp
