#include "coupling/frequency_point.h"

#include "core/constants.h"
#include "dem/ledger_guard.h"

#include <chrono>
#include <stdexcept>
#include <string>
#include <cmath>
#include <vector>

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

    /** @brief The ledgers checked at a cycle end (dem/ledger_guard.h): the particles' to its
     * tolerance, the structure's for finite energies (its step is stable by construction). */
    void check_ledgers(const fem::Structure& structure, const dem::DemStepper* particles, const double time_s)
    {
      if (particles != nullptr)
        dem::check_ledger(particles->ledger(), time_s);
      const fem::StructureEnergies s = structure.energies();
      if (!std::isfinite(s.kinetic + s.strain + s.dissipated + s.drive_work + s.wrench_work))
        throw std::runtime_error("the structure went unstable (non-finite energy) at t = " + std::to_string(time_s) +
                                 " s: reduce time/dt");
    }

    double wrapped(const double phase)
    {
      return std::remainder(phase, two_pi); // (-pi, pi]
    }
  } // namespace

  PointResult run_frequency_point(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup)
  {
    const auto  start = std::chrono::steady_clock::now();
    PointResult r;
    r.frequency_hz = setup.drive.frequency;
    r.start        = setup.start;

    structure.set_drive(setup.drive); // phase-continuous for a continued point
    if (setup.start != PointStart::continued)
    {
      // About static equilibrium under the settled fill's weight (no step load at the start),
      // in the linear steady state with the fill riding along as rigid mass (for a ride-along
      // point the answer itself: no transient to wait for) or at rest; the fill is carried to
      // the cavity's new state.
      structure.apply_wrench(particles != nullptr ? particles->wrench() : CavityWrench{});
      structure.start_from_equilibrium(setup.start == PointStart::steady, particles != nullptr ? particles->view().total_mass() : 0.0);
      if (particles != nullptr)
        particles->carry_with_cavity(structure.attachment_motion());
    }

    // Central differences lengthen the period by (w Dt)^2 / 24. With w Dt <= 0.005 at the drive
    // (1257 structure steps per cycle) that is 1e-6, 1/2000 of the half-power bandwidth zeta =
    // 2e-3, so the response is within 1e-3 of the model's exact FRF even on a resonance flank.
    const double   accuracy_step = 0.005 / (two_pi * setup.drive.frequency);
    CoupledStepper coupled(structure, particles, setup.dt, setup.substeps, accuracy_step);
    r.substeps = coupled.substeps();
    // One time origin for drive and fit: the fit's sin(Omega t) with t from the point's start is
    // the drive's sin(theta) shifted by theta at that start.
    const double             phase_at_start = structure.drive_phase();
    fem::SteadyStateDetector detector(setup.drive.frequency, setup.steady, 0.0);
    detector.add(0.0, structure.tip_displacement(), structure.tip_acceleration());

    // Energies at every cycle end, for the dissipation per cycle over the cycles the estimate uses.
    std::vector<CoupledEnergies> at_cycle_end = {coupled.energies()};
    double                       next_report  = 0.0;
    for (bool done = false; !done;)
    {
      coupled.step();
      const double t = coupled.time();
      done           = detector.add(t, structure.tip_displacement(), structure.tip_acceleration());
      if (setup.on_step)
        setup.on_step(t, structure);
      if (detector.n_cycles() + 1 != at_cycle_end.size())
      {
        at_cycle_end.push_back(coupled.energies());
        check_ledgers(structure, particles, t);
      }
      if (setup.on_progress && t >= next_report)
      {
        setup.on_progress(t / setup.steady.max_time);
        next_report = t + 0.01 * setup.steady.max_time;
      }
    }

    const fem::SteadyEstimate e     = detector.estimate();
    const double              omega = two_pi * setup.drive.frequency;
    r.tip_amplitude_m                = e.amplitude;
    r.tip_amplitude_stderr_m         = e.amplitude_stderr;
    r.n_batches                      = e.n_batches;
    r.batch_cycles                   = e.batch_cycles;
    r.tip_phase_rad                  = wrapped(e.fit.phase - phase_at_start);
    r.tip_amplitude_accel_m          = e.rms * std::sqrt(2.0) / (omega * omega);
    r.converged                      = detector.converged();
    r.simulated_time_s               = coupled.time();
    r.averaged_time_s                = e.n_cycles / setup.drive.frequency;
    r.steps = particles != nullptr ? coupled.dem_steps()
                                   : static_cast<std::uint64_t>(std::llround(coupled.time() / coupled.structure_step()));
    r.total = coupled.energies();
    check_ledgers(structure, particles, coupled.time());
    if (e.n_cycles > 0)
      r.per_cycle = difference(at_cycle_end[e.first_cycle + e.n_cycles], at_cycle_end[e.first_cycle], 1.0 / e.n_cycles);
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
} // namespace pdamp::coupling
