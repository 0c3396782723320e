#include "coupling/point_fields.h"

#include <stdexcept>
#include <string>

namespace pdamp::coupling
{
  // Each row: dataset, JSON key, unit, help, kind, get, set, and the table column if any. A member of PointResult that is not
  // in this list is lost between ranks and missing from every file
  // (tests/coupling/point_fields_test.cc packs a point whose every member differs from its default).
#define PD_REAL(member) [](const PointResult& r) { return static_cast<double>(r.member); }, \
                        [](PointResult& r, const double v) { r.member = v; }
#define PD_WHOLE(member, type) [](const PointResult& r) { return static_cast<double>(r.member); }, \
                               [](PointResult& r, const double v) { r.member = static_cast<type>(v); } // exact below 2^53
  const std::vector<PointField>& point_fields()
  {
    static const std::vector<PointField> fields = {
      {"frequency", "frequency_hz", "Hz", "drive frequency", FieldKind::real, PD_REAL(frequency_hz),
       {"frequency [Hz]", "%.4f"}},
      {"tip_amplitude", "tip_amplitude_m", "m",
       "first-harmonic tip amplitude, one fit over the averaged cycles (fem/steady_state.h)", FieldKind::real,
       PD_REAL(tip_amplitude_m), {"tip amplitude [m]", "%.6e"}},
      {"tip_amplitude_stderr", "tip_amplitude_stderr_m", "m", "its standard error", FieldKind::real,
       PD_REAL(tip_amplitude_stderr_m), {"std. error [m]", "%.3e"}},
      {"tip_amplitude_cycle_mean", "tip_amplitude_cycle_mean_m", "m",
       "mean of the averaged cycles' own first-harmonic amplitudes", FieldKind::real,
       PD_REAL(tip_amplitude_cycle_mean_m)},
      {"n_batches", "n_batches", "1", "batches of the standard error", FieldKind::count, PD_WHOLE(n_batches, unsigned int)},
      {"batch_cycles", "batch_cycles", "1", "drive cycles per batch", FieldKind::count,
       PD_WHOLE(batch_cycles, unsigned int)},
      {"tip_phase", "tip_phase_rad", "rad", "phase of the fit against the drive's sin", FieldKind::real,
       PD_REAL(tip_phase_rad), {"phase [rad]", "%.4f"}},
      {"tip_amplitude_accel", "tip_amplitude_accel_m", "m",
       "tip acceleration RMS x sqrt 2 / omega^2 over the averaged cycles (the paper's test processing)",
       FieldKind::real, PD_REAL(tip_amplitude_accel_m), {"accel. amplitude [m]", "%.6e"}},
      {"converged", "converged", "1", "the steady-state rule stopped the point before time/max", FieldKind::flag,
       [](const PointResult& r) { return r.converged ? 1.0 : 0.0; },
       [](PointResult& r, const double v) { r.converged = v > 0.5; }, {"steady"}},
      {"simulated_time", "simulated_time_s", "s", "drive time, settling excluded", FieldKind::real,
       PD_REAL(simulated_time_s), {"drive time [s]", "%.3f"}},
      {"averaged_time", "averaged_time_s", "s", "drive time the estimate rests on", FieldKind::real,
       PD_REAL(averaged_time_s)},
      {"steps", "steps", "1", "DEM steps (structure steps without particles) of the drive", FieldKind::count,
       PD_WHOLE(steps, std::uint64_t)},
      {"wall_time", "wall_time_s", "s", "wall time of the point", FieldKind::real, PD_REAL(wall_time_s),
       {"wall [s]", "%.2f"}},
      {"substeps", "substeps", "1", "DEM steps per structure step", FieldKind::count, PD_WHOLE(substeps, unsigned int)},
      {"under_resolved_contacts", "under_resolved_contacts", "1",
       "contacts that closed in fewer than 5 steps during the drive (dem/step_accuracy.h)", FieldKind::count,
       PD_WHOLE(fast_closings, std::uint64_t)},
      {"start", "start", "1", "how the point began (codes: the attribute start_codes)", FieldKind::start,
       [](const PointResult& r) { return static_cast<double>(r.start); },
       [](PointResult& r, const double v) { r.start = static_cast<PointStart>(static_cast<int>(v)); }},
      {"regime", "regime", "1", "what the fill did over the averaged cycles (codes: regime_codes)", FieldKind::regime,
       [](const PointResult& r) { return static_cast<double>(r.regime); },
       [](PointResult& r, const double v) { r.regime = static_cast<PointRegime>(static_cast<int>(v)); },
       {"regime", nullptr, 10}},
      {"fill_model", "fill_model", "1", "how the point carried the fill (codes: fill_model_codes)", FieldKind::fill_model,
       [](const PointResult& r) { return static_cast<double>(r.fill_model); },
       [](PointResult& r, const double v) { r.fill_model = static_cast<PointFill>(static_cast<int>(v)); },
       {"fill", nullptr, 5}},
      {"rigid_gamma", "rigid_gamma", "1",
       "cavity peak acceleration / g predicted with the fill rigid, before the point (particles/model = auto)",
       FieldKind::real, PD_REAL(rigid_gamma)},
      {"settle_time", "settle_time_s", "s", "settling of the bed the point's fill came from (0: no fill)",
       FieldKind::real, PD_REAL(settle_time_s)},
      {"settle_kinetic_energy", "settle_kinetic_energy_j", "J", "the bed's kinetic energy at the end of settling",
       FieldKind::real, PD_REAL(settle_kinetic_energy_j)},
      // Energies per drive cycle over the averaged cycles; the ledger's terms (coupling/coupled_stepper.h).
      {"dissipated_per_cycle_structural", "dissipated_per_cycle_j/structural_damping", "J",
       "dissipated per cycle by the structure's damping", FieldKind::real, PD_REAL(per_cycle.structural_damping)},
      {"dissipated_per_cycle_normal", "dissipated_per_cycle_j/normal", "J", "by normal contact", FieldKind::real,
       PD_REAL(per_cycle.dissipated_normal)},
      {"dissipated_per_cycle_friction_pp", "dissipated_per_cycle_j/friction_particle_particle", "J",
       "by particle-particle friction", FieldKind::real, PD_REAL(per_cycle.dissipated_friction_pp)},
      {"dissipated_per_cycle_friction_pw", "dissipated_per_cycle_j/friction_particle_wall", "J",
       "by particle-wall friction", FieldKind::real, PD_REAL(per_cycle.dissipated_friction_pw)},
      {nullptr, "dissipated_per_cycle_j/total", "J", "the four together", FieldKind::real,
       [](const PointResult& r) { return r.per_cycle.dissipated(); }, nullptr},
      {nullptr, nullptr, "J", "drive work per cycle", FieldKind::real, PD_REAL(per_cycle.drive_work)},
      {nullptr, nullptr, "J", "change of structure energy per cycle", FieldKind::real, PD_REAL(per_cycle.structure_stored)},
      {nullptr, nullptr, "J", "change of particle energy per cycle", FieldKind::real, PD_REAL(per_cycle.particles_stored)},
      {nullptr, nullptr, "J", "coupling mismatch per cycle", FieldKind::real, PD_REAL(per_cycle.coupling_mismatch)},
      // Energies since the drive started.
      {"energy_residual", "energy_residual_j", "J", "drive work - stored - dissipated since the drive started",
       FieldKind::real, [](const PointResult& r) { return r.total.residual(); }, nullptr},
      {"drive_work", "drive_work_j", "J", "work of the drive since it started", FieldKind::real, PD_REAL(total.drive_work)},
      {nullptr, "dissipated_j", "J", "dissipated since the drive started, every mechanism", FieldKind::real,
       [](const PointResult& r) { return r.total.dissipated(); }, nullptr},
      {nullptr, "coupling_mismatch_j", "J", "work of the fill on the cavity plus the walls' on the fill (multi-rate error)",
       FieldKind::real, PD_REAL(total.coupling_mismatch)},
      {nullptr, nullptr, "J", "change of structure energy", FieldKind::real, PD_REAL(total.structure_stored)},
      {nullptr, nullptr, "J", "change of particle energy", FieldKind::real, PD_REAL(total.particles_stored)},
      {nullptr, nullptr, "J", "dissipated by structural damping", FieldKind::real, PD_REAL(total.structural_damping)},
      {nullptr, nullptr, "J", "by normal contact", FieldKind::real, PD_REAL(total.dissipated_normal)},
      {nullptr, nullptr, "J", "by particle-particle friction", FieldKind::real, PD_REAL(total.dissipated_friction_pp)},
      {nullptr, nullptr, "J", "by particle-wall friction", FieldKind::real, PD_REAL(total.dissipated_friction_pw)},
    };
    return fields;
  }
#undef PD_REAL
#undef PD_WHOLE

  std::vector<double> pack_point(const PointResult& r)
  {
    std::vector<double> numbers;
    for (const PointField& f : point_fields())
      if (f.set)
        numbers.push_back(f.get(r));
    return numbers;
  }

  PointResult unpack_point(const std::vector<double>& numbers)
  {
    PointResult r;
    std::size_t k = 0;
    for (const PointField& f : point_fields())
      if (f.set)
      {
        if (k == numbers.size())
          throw std::invalid_argument("a packed point of " + std::to_string(numbers.size()) + " numbers is too short");
        f.set(r, numbers[k++]);
      }
    if (k != numbers.size())
      throw std::invalid_argument("a packed point of " + std::to_string(numbers.size()) + " numbers is too long");
    return r;
  }
} // namespace pdamp::coupling
