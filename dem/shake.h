#pragma once
/**
 * @file shake.h
 * @brief The shake experiment (`pdamp shake`): spheres settle in the cavity at rest, then the
 * cavity follows a prescribed vertical motion z(t). No I/O: time series go to a callback.
 */
#include "dem/energy_ledger.h"
#include "dem/parameters.h"
#include "dem/particles.h"
#include "core/cavity_boundary.h"
#include "dem/stepper.h"

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <functional>
#include <vector>

namespace pdamp::dem
{
  /**
   * @brief Cavity state at shaking time t (t = 0 when shaking starts; at rest before):
   * `sin`: z = A sin(w t); `one-minus-cos`: z = A (1 - cos w t), as the peers' `wiggle`.
   */
  pdamp::CavityMotion shake_motion(const ShakeParameters& shake, double t);

  /** @brief One sample of the shaken run's time series. */
  struct ShakeSample
  {
    double          time_s;       ///< shaking time (negative while settling) [s]
    double          cavity_z_m;   ///< cavity displacement [m]
    double          cavity_vz_m_s; ///< cavity velocity [m/s]
    Eigen::Vector3d wall_force_n; ///< force of the particles on the cavity [N]
    EnergyLedger    ledger;       ///< energy account [J]
    std::size_t     n_contacts;   ///< touching contacts, pairs and walls [-]
    const Particles* particles;   ///< state for snapshots (full-step velocities); valid during the callback only
    const BoxCavity* cavity;      ///< the cavity then (its pose, for pictures); valid during the callback only
  };

  struct ShakeCycle;

  /** @brief Inputs of a shaken run. */
  struct ShakeSetup
  {
    ShakeParameters shake;     ///< form, amplitude, frequency, duration, window
    StepperSetup    stepper;   ///< material, cavity inside size, dt, options (motion is set here)
    double          settle_s = 0.02; ///< settling time at rest before shaking [s]
    double          sample_interval_s = 0.0; ///< time between samples; 0: no samples [s]
    bool            thrown = false; ///< after settling, the fill thrown up (dem/thrown_start.h) as the shaking starts
    /// Record every whole cycle of the window (ShakeResult::cycles). Off, a shake costs what it
    /// did without: the record is a sine, a cosine and a pass over the spheres per step.
    bool            record_cycles = false;
    /// With record_cycles: called with the cycles recorded so far after each one closes; true
    /// ends the shake there (a cell measured well enough). Empty: the whole window.
    std::function<bool(const std::vector<ShakeCycle>&)> enough_cycles;
    std::function<void(const ShakeSample&)> on_sample;  ///< receives the samples (may be empty)
    std::function<void(double)>             on_progress; ///< fraction done in [0, 1], about every 1 % (may be empty)
    /// Every 10000 shaking steps (where the ledger is checked): called with a function that
    /// saves the shake's state, where a checkpoint may be written (may be empty).
    std::function<void(const std::function<void(StateArchive&)>& save)> at_checkpoint;
    /// Restart: an archive positioned at the shake's state (the caller's part read first);
    /// settling is not redone. nullptr: a fresh run.
    StateArchive* restore = nullptr;
    /// A fill already settled (dem/settle.h) with this setup's stepper options and step: it is
    /// cloned and shaken at once, run_shake's particles and settle_s are not used. nullptr: the
    /// particles settle for settle_s first.
    const DemStepper* settled = nullptr;
  };

  /** @brief Dissipated power split by mechanism [W]. */
  struct MechanismPower
  {
    double normal_w;      ///< viscoelastic / damped normal contact
    double friction_pp_w; ///< particle-particle friction
    double friction_pw_w; ///< particle-wall friction
  };

  /**
   * @brief One whole drive cycle inside the window: first harmonics with x(t) = Re(X e^{i w t}),
   * X = (2/T) sum_k x(t_k) e^{-i w t_k} dt over the cycle's steps, and what it dissipated. The
   * force is the one the walls exert on the fill, vertical, with the fill's static weight
   * removed: for a fill moving with the cavity it is the fill's mass times the cavity's
   * acceleration, so force over acceleration is the fill's apparent mass
   * (coupling/fill_characterization.h).
   */
  struct ShakeCycle
  {
    std::complex<double> wall_force_n;       ///< first harmonic of the walls' dynamic force on the fill, z [N]
    std::complex<double> cavity_accel_m_s2;  ///< first harmonic of the cavity's acceleration, z [m/s^2]
    double               dissipated_normal_j;
    double               dissipated_friction_pp_j;
    double               dissipated_friction_pw_j;
    double               work_walls_j;       ///< work of the walls on the fill over the cycle [J]
    double               mechanical_change_j; ///< change of the fill's kinetic, gravitational and elastic energy over the cycle [J]
    /// The regime, from where the spheres are at each step's end: a sphere touches a wall when it
    /// reaches it (overlap >= 0). The floor's contact ends where the last sphere leaves it.
    double               floor_contact_fraction; ///< of the cycle's steps with a sphere on the floor [-]
    double               lid_contact_fraction;   ///< with a sphere on the lid [-]
    double               lid_impacts;            ///< times the lid went from no sphere to one or more [-]
    /// theta (mod 2 pi) of the motion z = z0 + A sin(theta) where the floor's contact first ended
    /// in the cycle (w t for ShakeForm::sin, w t - pi / 2 for one_minus_cos); NaN if it did not
    double               lift_off_phase_rad;
  };

  /** @brief Outcome of a shaken run; powers are averages over the last `window` of shaking. */
  struct ShakeResult
  {
    double         power_w;              ///< dissipated power [W]
    MechanismPower power_by_mechanism_w; ///< its split [W]
    double         input_power_w;        ///< power the walls put in over the window [W]
    double         wall_force_rms_n;     ///< rms of the vertical force on the cavity over the window [N]
    double         energy_residual_j;    ///< ledger residual at the end of the run (settling included) [J]
    double         dissipated_j;         ///< energy dissipated over the window [J]
    std::uint32_t  n_particles;          ///< [-]
    std::uint64_t  steps;                ///< settling + shaking steps
    double         us_per_step;          ///< wall-clock per shaking step (settling excluded, as LAMMPS' loop time of its shaking run), callbacks included [us]
    double         cpu_us_per_step;      ///< process CPU time per shaking step (std::clock), callbacks included [us]
    std::uint64_t  n_rebuilds;           ///< neighbour rebuilds [-]
    std::uint64_t  n_fast_closings;      ///< contacts closed too fast for the step, settling included (DemStepper::n_fast_closings) [-]
    double         mean_contacts;        ///< touching pairs + wall contacts, mean over the shaking steps (every 100th step counted) [-]
    ClosingSpeeds  largest_closing;      ///< the fastest approach speeds contacts closed at, settling included (DemStepper::largest_closing_speeds) [m/s]
    std::vector<ShakeCycle> cycles;      ///< every whole drive cycle inside the window, in order (ShakeSetup::record_cycles)
  };

  /**
   * @brief Settle, then shake.
   * @param[in] setup     see ShakeSetup
   * @param[in] particles initial state in the cavity frame (cavity at rest at the world origin)
   */
  ShakeResult run_shake(const ShakeSetup& setup, Particles particles);
} // namespace pdamp::dem
