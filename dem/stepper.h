#pragma once
/**
 * @file stepper.h
 * @brief The DEM time stepper seen from outside: one virtual call per step (never inside a pair
 * loop); the contact law is a template parameter of the implementation (granular_stepper.h),
 * chosen at run time through the registry (contact_law_registry.h).
 */
#include "core/scene_defaults.h"
#include "dem/box_cavity.h"
#include "dem/energy_ledger.h"
#include "dem/parameters.h"
#include "dem/particle_view.h"
#include "dem/particles.h"
#include "core/cavity_boundary.h"
#include "core/constants.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>

namespace pdamp::dem
{
  /** @brief Numerical settings of the stepper. */
  struct StepperOptions
  {
    Eigen::Vector3d gravity_world = Eigen::Vector3d(0.0, 0.0, -gravity); ///< [m/s^2] (docs/design.md section 1)
    double skin_fraction = 0.025;      ///< neighbour skin / largest diameter [-] (peers: 0.025 best; measured best here too)
    bool   reorder_on_rebuild = false; ///< sort particles by cell at each rebuild (locality for large n)
  };

  /** @brief Approach speeds (relative normal velocity) of closing contacts, by kind [m/s]. */
  struct ClosingSpeeds
  {
    double pair = 0.0; ///< particle-particle
    double wall = 0.0; ///< particle-wall
  };

  /** @brief Everything a stepper is built from besides the particles. */
  struct StepperSetup
  {
    MaterialParameters  material;                                     ///< law and its constants
    /// cavity inside x, y, z [m]
    Eigen::Vector3d inside_size = Eigen::Vector3d(scene_defaults::cavity_length, scene_defaults::cavity_width,
                                                  scene_defaults::cavity_height);
    double              dt          = scene_defaults::time_step;               ///< fixed time step [s]
    StepperOptions      options;                                      ///< numerical settings
    pdamp::CavityMotion motion;                                       ///< cavity state at t = 0
  };

  /**
   * @brief Velocity-Verlet DEM stepper for spheres in a moving box cavity. Forces are
   * evaluated once per step at positions t+dt and half-step velocities (as LAMMPS nve/sphere).
   */
  class DemStepper
  {
  public:
    virtual ~DemStepper() = default;

    /**
     * @brief Advance by dt. @param[in] motion_next the cavity's state at the new time t + dt.
     */
    virtual void step(const pdamp::CavityMotion& motion_next) = 0;

    /**
     * @brief Save or restore the whole state (particles, contact rows with their histories in
     * their order, ledger work, counters, time) for checkpoint and restart: a stepper built from
     * the same case and restored steps on exactly as the one saved (core/state_archive.h).
     */
    virtual void checkpoint(StateArchive& a) = 0;

    /** @brief An independent copy of the whole state (particles, contact histories, ledger). */
    virtual std::unique_ptr<DemStepper> clone() const = 0;

    /**
     * @brief Carry the fill rigidly to a new cavity state, as if bolted to it: each sphere keeps
     * its position and velocity relative to the cavity (and its spin relative to the cavity's)
     * and takes the new cavity's rigid motion, x' = c' + R' R^T (x - c), v' = v_c' + w' x
     * (x' - c') + R' R^T v_rel. Used to start a driven point with a settled fill moving with
     * the structure. The contacts' overlaps are unchanged; their tangential springs are not
     * rotated (the cavity turns by ~1e-3 rad). The change of mechanical energy is booked as an
     * input of the ledger's initial state (EnergyLedger::initial_mechanical), so its residual
     * is unchanged. The neighbour lists are rebuilt.
     */
    virtual void carry_with_cavity(const pdamp::CavityMotion& motion) = 0;

    /**
     * @brief Add one velocity to every sphere (a thrown fill: the start that puts a fill on a
     * bouncing branch, coupling/point_start.h). The change of mechanical energy is booked as an
     * input of the ledger's initial state, as carry_with_cavity() books its own.
     * @param[in] velocity_world added to each sphere's velocity [m/s]
     */
    virtual void throw_fill(const Eigen::Vector3d& velocity_world) = 0;

    /**
     * @brief Particles at the current time level, velocities at full steps: a copy, refreshed on
     * the first call after a step (O(n)). The reference is valid until the next call of step();
     * call again after stepping. To read a few arrays, view() copies nothing.
     */
    virtual const Particles& particles() const = 0;

    /**
     * @brief The same state as particles() without a copy: arrays by reference, full-step
     * velocities formed only when asked. Valid until the next call of step().
     */
    virtual ParticleView view() const = 0;

    /** @brief The cavity (geometry and current motion). */
    virtual const BoxCavity& cavity() const = 0;

    /** @brief Force and moment (about the inside centre) the particles exert on the cavity at the last force evaluation. */
    virtual const pdamp::CavityWrench& wrench() const = 0;

    /** @brief Energy account now (computes the stored energies, O(n_contacts)). */
    virtual EnergyLedger ledger() const = 0;

    /**
     * @brief The run-time ledger checks of a check point (dem/ledger_guard.h): the residual
     * (check_ledger) and no mechanism's dissipation fallen since the last call (or since
     * construction: check_dissipation); this ledger is the next call's reference (a copy and a
     * checkpoint carry it). Call it where the run checks, not more often: the reference moves.
     * @param[in] time_s the run's time, for the messages [s]
     * @throws std::runtime_error from either check
     */
    virtual void check_ledger(double time_s) = 0;

    /** @brief Simulated time since construction [s]. */
    virtual double time() const = 0;

    /** @brief Time step [s]. */
    virtual double dt() const = 0;

    /** @brief Steps taken. */
    virtual std::uint64_t n_steps() const = 0;

    /** @brief Neighbour rebuilds so far (construction included). */
    virtual std::uint64_t n_rebuilds() const = 0;

    /** @brief Touching particle-particle contacts at the last force evaluation. */
    virtual std::size_t n_touching_pairs() const = 0;

    /** @brief Touching particle-wall contacts at the last force evaluation. */
    virtual std::size_t n_touching_walls() const = 0;

    /**
     * @brief Shortest elastic Hertz collision time of the law for the smallest sphere, against a
     * sphere or a wall, at impact speed `speed` [s].
     */
    virtual double collision_time(double speed) const = 0;

    /**
     * @brief Contacts that closed at an approach speed their contact cannot be resolved at: fewer
     * than warn_steps_per_contact (dem/step_accuracy.h) steps by the elastic Hertz time, since
     * construction (a copy carries its count).
     */
    virtual std::uint64_t n_fast_closings() const = 0;

    /**
     * @brief The largest approach speeds at which a contact closed since construction (a copy
     * carries them), pairs and walls apart: what the fastest-impact bound of step_accuracy.h
     * must hold [m/s].
     */
    virtual ClosingSpeeds largest_closing_speeds() const = 0;
  };
} // namespace pdamp::dem
