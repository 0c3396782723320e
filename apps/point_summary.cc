#include "apps/point_summary.h"

namespace pdamp
{
  JsonObject dissipation_json(const coupling::CoupledEnergies& c)
  {
    JsonObject d;
    d.add("structural_damping", c.structural_damping)
      .add("normal", c.dissipated_normal)
      .add("friction_particle_particle", c.dissipated_friction_pp)
      .add("friction_particle_wall", c.dissipated_friction_pw)
      .add("total", c.dissipated());
    return d;
  }

  JsonObject point_summary(const coupling::PointResult& r)
  {
    JsonObject j;
    j.add("frequency_hz", r.frequency_hz)
      .add("tip_amplitude_m", r.tip_amplitude_m)
      .add("tip_amplitude_stderr_m", r.tip_amplitude_stderr_m)
      .add("tip_amplitude_cycle_mean_m", r.tip_amplitude_cycle_mean_m)
      .add("regime", option_keyword(r.regime))
      .add("n_batches", static_cast<unsigned long long>(r.n_batches))
      .add("batch_cycles", static_cast<unsigned long long>(r.batch_cycles))
      .add("tip_phase_rad", r.tip_phase_rad)
      .add("tip_amplitude_accel_m", r.tip_amplitude_accel_m)
      .add("converged", r.converged)
      .add("simulated_time_s", r.simulated_time_s)
      .add("averaged_time_s", r.averaged_time_s)
      .add("start", option_keyword(r.start))
      .add("settle_time_s", r.settle_time_s)
      .add("settle_kinetic_energy_j", r.settle_kinetic_energy_j)
      .add("steps", static_cast<unsigned long long>(r.steps))
      .add("wall_time_s", r.wall_time_s)
      .add("dissipated_per_cycle_j", dissipation_json(r.per_cycle))
      .add("energy_residual_j", r.total.residual())
      .add("drive_work_j", r.total.drive_work)
      .add("dissipated_j", r.total.dissipated())
      .add("coupling_mismatch_j", r.total.coupling_mismatch)
      .add("substeps", static_cast<unsigned long long>(r.substeps))
      .add("under_resolved_contacts", static_cast<unsigned long long>(r.fast_closings));
    return j;
  }

  void write_point(ResultsFile& f, const std::string& g, const coupling::PointResult& r)
  {
    f.write_scalar(g + "/frequency", r.frequency_hz, "Hz");
    f.write_scalar(g + "/tip_amplitude", r.tip_amplitude_m, "m");
    f.write_scalar(g + "/tip_amplitude_stderr", r.tip_amplitude_stderr_m, "m");
    f.write_scalar(g + "/tip_amplitude_cycle_mean", r.tip_amplitude_cycle_mean_m, "m");
    f.write_scalar(g + "/regime", static_cast<double>(r.regime), "1");
    f.write_scalar(g + "/n_batches", static_cast<double>(r.n_batches), "1");
    f.write_scalar(g + "/averaged_time", r.averaged_time_s, "s");
    f.write_scalar(g + "/settle_time", r.settle_time_s, "s");
    f.write_scalar(g + "/settle_kinetic_energy", r.settle_kinetic_energy_j, "J");
    f.write_scalar(g + "/tip_phase", r.tip_phase_rad, "rad");
    f.write_scalar(g + "/tip_amplitude_accel", r.tip_amplitude_accel_m, "m");
    f.write_scalar(g + "/converged", r.converged ? 1.0 : 0.0, "1");
    f.write_scalar(g + "/simulated_time", r.simulated_time_s, "s");
    f.write_scalar(g + "/wall_time", r.wall_time_s, "s");
    f.write_scalar(g + "/steps", static_cast<double>(r.steps), "1");
    f.write_scalar(g + "/dissipated_per_cycle_structural", r.per_cycle.structural_damping, "J");
    f.write_scalar(g + "/dissipated_per_cycle_normal", r.per_cycle.dissipated_normal, "J");
    f.write_scalar(g + "/dissipated_per_cycle_friction_pp", r.per_cycle.dissipated_friction_pp, "J");
    f.write_scalar(g + "/dissipated_per_cycle_friction_pw", r.per_cycle.dissipated_friction_pw, "J");
    f.write_scalar(g + "/energy_residual", r.total.residual(), "J");
    f.write_scalar(g + "/drive_work", r.total.drive_work, "J");
  }
} // namespace pdamp
