#include "coupling/frequency_point.h"

#include "core/constants.h"
#include "dem/ledger_guard.h"
#include "dem/thrown_start.h"

#include <Eigen/Core>

#include <algorithm>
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
    void check_ledgers(const fem::Structure& structure, dem::DemStepper* particles, const double time_s)
    {
      if (particles != nullptr)
        particles->check_ledger(time_s);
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

  namespace
  {
    /// Applies the point's start to the structure and fill, before the stepper is built on them.
    PointStart started(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup)
    {
      structure.set_drive(setup.drive); // phase-continuous for a continued point
      if (setup.start != PointStart::continued)
      {
        // About static equilibrium under the settled fill's weight (no step load at the start),
        // in the linear steady state with the fill riding along as rigid mass (for a ride-along
        // point the answer itself: no transient to wait for) or at rest; the fill is carried to
        // the cavity's new state.
        structure.apply_wrench(particles != nullptr ? particles->wrench() : CavityWrench{});
        structure.start_from_equilibrium(setup.start != PointStart::rest,
                                         particles != nullptr ? particles->view().total_mass() : 0.0);
        if (particles != nullptr)
          particles->carry_with_cavity(setup.follow_rotation ? structure.attachment_motion()
                                                             : translation_only(structure.attachment_motion()));
        if (particles != nullptr && setup.start == PointStart::thrown)
          particles->throw_fill(dem::thrown_start_velocity(*particles)); // dem/thrown_start.h
      }
      return setup.start;
    }

    /**
     * @brief Bouncing or riding along, from what the averaged cycles did. A fill cannot lift off
     * while the cavity's peak acceleration (the accelerometer amplitude times omega^2) is below
     * g; above it, it bounces when its normal contacts dissipate at least 1e-4 of its kinetic
     * energy at the cavity's velocity per cycle. Measured on the Olson set (docs/olson2003):
     * riding beds lose 1e-8 to 3e-5 of it per cycle at any level, bouncing fills 8e-3 (the 64
     * fill just past lift-off) to 0.5 (one sphere); a resting 512 bed's contact chatter reaches
     * 1e-2 far below lift-off, where the first rule holds.
     */
    PointRegime regime(const PointResult& r, const double omega, const double fill_mass)
    {
      const double peak_acceleration = r.tip_amplitude_accel_m * omega * omega;
      const double kinetic = 0.5 * fill_mass * std::pow(omega * r.tip_amplitude_m, 2);
      return peak_acceleration >= gravity && r.per_cycle.dissipated_normal >= 1e-4 * kinetic ? PointRegime::bouncing
                                                                                            : PointRegime::ride_along;
    }

    // Central differences lengthen the period by (w Dt)^2 / 24. With w Dt <= 0.005 at the drive
    // (1257 structure steps per cycle) that is 1e-6, 1/2000 of the half-power bandwidth zeta =
    // 2e-3, so the response is within 1e-3 of the model's exact FRF even on a resonance flank.
    double accuracy_step(const double frequency) { return 0.005 / (two_pi * frequency); }
  } // namespace

  PointRun::PointRun(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup)
    : structure_(structure)
    , particles_(particles)
    , setup_(setup)
    , start_(started(structure, particles, setup))
    // One time origin for drive and fit: the fit's sin(Omega t) with t from the point's start is
    // the drive's sin(theta) shifted by theta at that start.
    , phase_at_start_(structure.drive_phase())
    , coupled_(structure, particles, setup.dt, setup.substeps, accuracy_step(setup.drive.frequency),
               setup.follow_rotation)
    , detector_(setup.drive.frequency, setup.steady, 0.0)
  {
    detector_.add(0.0, structure.tip_displacement(), structure.tip_acceleration());
    // Energies at every cycle end, for the dissipation per cycle over the cycles the estimate uses.
    at_cycle_end_ = {coupled_.energies()};
  }

  void PointRun::checkpoint(StateArchive& a)
  {
    a.expect_equal(setup_.drive.frequency, "drive frequency");
    a(start_, phase_at_start_, coupled_, detector_, at_cycle_end_, next_report_);
    double wall = wall_before_ + wall_s_;
    a(wall);
    if (a.loading())
    {
      wall_before_ = wall;
      wall_s_      = 0.0;
    }
  }

  void PointRun::run()
  {
    const auto  start = std::chrono::steady_clock::now();
    const auto save_point = [this](StateArchive& a) { checkpoint(a); };
    for (bool done = detector_.converged(); !done;)
    {
      coupled_.step();
      const double t = coupled_.time();
      done           = detector_.add(t, structure_.tip_displacement(), structure_.tip_acceleration());
      if (setup_.on_step)
        setup_.on_step(t, structure_);
      if (detector_.n_cycles() + 1 != at_cycle_end_.size())
      {
        at_cycle_end_.push_back(coupled_.energies());
        check_ledgers(structure_, particles_, t);
        wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (setup_.at_cycle_end && !done)
          setup_.at_cycle_end(save_point);
      }
      if (setup_.on_progress && t >= next_report_)
      {
        setup_.on_progress(t / setup_.steady.max_time);
        next_report_ = t + 0.01 * setup_.steady.max_time;
      }
    }
    check_ledgers(structure_, particles_, coupled_.time());
    wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  PointResult PointRun::result() const
  {
    PointResult r;
    r.frequency_hz                   = setup_.drive.frequency;
    r.start                          = start_;
    r.substeps                       = coupled_.substeps();
    const fem::SteadyEstimate e      = detector_.estimate();
    const double              omega  = two_pi * setup_.drive.frequency;
    r.tip_amplitude_m                = e.amplitude;
    r.tip_amplitude_stderr_m         = e.amplitude_stderr;
    r.tip_amplitude_cycle_mean_m     = e.cycle_mean_amplitude;
    r.n_batches                      = e.n_batches;
    r.batch_cycles                   = e.batch_cycles;
    r.tip_phase_rad                  = wrapped(e.fit.phase - phase_at_start_);
    r.tip_amplitude_accel_m          = e.rms * std::sqrt(2.0) / (omega * omega);
    r.converged                      = detector_.converged();
    r.simulated_time_s               = coupled_.time();
    r.averaged_time_s                = e.n_cycles / setup_.drive.frequency;
    r.steps = particles_ != nullptr
                ? coupled_.dem_steps()
                : static_cast<std::uint64_t>(std::llround(coupled_.time() / coupled_.structure_step()));
    r.total = coupled_.energies();
    if (e.n_cycles > 0)
      r.per_cycle =
        difference(at_cycle_end_[e.first_cycle + e.n_cycles], at_cycle_end_[e.first_cycle], 1.0 / e.n_cycles);
    r.wall_time_s = wall_before_ + wall_s_;
    if (particles_ != nullptr)
      r.regime = regime(r, omega, particles_->view().total_mass());
    return r;
  }

  PointResult run_frequency_point(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup)
  {
    PointRun point(structure, particles, setup);
    point.run();
    return point.result();
  }
} // namespace pdamp::coupling
