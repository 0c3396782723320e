#include "coupling/frequency_point.h"


#include "core/constants.h"
#include "dem/settle.h"

#include <chrono>
#include <cmath>

namespace pdamp::coupling
{
  namespace
  {
    CoupledEnergies difference(const CoupledEnergies& a, const CoupledEnergies& b, const double scale)
    {
      CoupledEnergies d;
      d.drive_work             = (a.drive_work - b.drive_work) * scale;
      d.structure_stored       = (a.structure_stored - b.structure_stored) * scale;
      d.particles_stored       = (a.particles_stored - b.particles_stored) * scale;
      d.structural_damping     = (a.structural_damping - b.structural_damping) * scale;
      d.dissipated_normal      = (a.dissipated_normal - b.dissipated_normal) * scale;
      d.dissipated_friction_pp = (a.dissipated_friction_pp - b.dissipated_friction_pp) * scale;
      d.dissipated_friction_pw = (a.dissipated_friction_pw - b.dissipated_friction_pw) * scale;
      d.coupling_mismatch      = (a.coupling_mismatch - b.coupling_mismatch) * scale;
      return d;
    }
  } // namespace

  PointResult run_frequency_point(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup)
  {
    const auto  start = std::chrono::steady_clock::now();
    PointResult r;
    r.frequency_hz = setup.drive.frequency;

    // Settling: the structure is held at rest (its weight and the fill's static load are left
    // out, docs/design.md section 1); the bed comes to rest on the cavity floor.
    if (particles != nullptr)
    {
      dem::SettleOptions settling;
      settling.duration = setup.settle;
      settling.motion   = structure.attachment_motion();
      r.steps += dem::settle(*particles, settling).steps;
    }

    // Central differences lengthen the period by (w Dt)^2 / 24. With w Dt <= 0.005 at the drive
    // (1257 structure steps per cycle) that is 1e-6, 1/2000 of the half-power bandwidth zeta =
    // 2e-3, so the response is within 1e-3 of the model's exact FRF even on a resonance flank.
    const double   accuracy_step = 0.005 / (two_pi * setup.drive.frequency);
    CoupledStepper coupled(structure, particles, setup.dt, setup.substeps, accuracy_step);
    r.substeps = coupled.substeps();
    structure.set_drive(setup.drive);
    fem::SteadyStateDetector detector(setup.drive.frequency, setup.steady, 0.0);
    detector.add(0.0, structure.tip_displacement(), structure.tip_acceleration());

    // Energies at the last two window ends give the dissipation per cycle of the last window.
    CoupledEnergies at_last_window, at_window_before;
    unsigned int    windows_seen = 0;
    double          next_report  = 0.0;
    for (bool done = false; !done;)
    {
      coupled.step();
      const double t = coupled.time();
      done           = detector.add(t, structure.tip_displacement(), structure.tip_acceleration());
      if (setup.on_step)
        setup.on_step(t, structure);
      if (detector.n_windows() != windows_seen)
      {
        windows_seen     = detector.n_windows();
        at_window_before = at_last_window;
        at_last_window   = coupled.energies();
      }
      if (setup.on_progress && t >= next_report)
      {
        setup.on_progress(t / setup.steady.max_time);
        next_report = t + 0.01 * setup.steady.max_time;
      }
    }

    const fem::HarmonicEstimate e     = detector.estimate();
    const double                omega = two_pi * setup.drive.frequency;
    r.tip_amplitude_m                 = e.amplitude;
    r.tip_phase_rad                   = e.phase;
    r.tip_amplitude_accel_m           = detector.rms() * std::sqrt(2.0) / (omega * omega);
    r.converged                       = detector.converged();
    r.simulated_time_s                = coupled.time();
    r.steps += particles != nullptr ? coupled.dem_steps() : 0;
    if (particles == nullptr)
      r.steps += static_cast<std::uint64_t>(std::llround(coupled.time() / coupled.structure_step()));
    r.total = coupled.energies();
    if (windows_seen >= 2)
      r.per_cycle = difference(at_last_window, at_window_before, 1.0 / setup.steady.window_cycles);
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
} // namespace pdamp::coupling
