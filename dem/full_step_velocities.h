#pragma once
/**
 * @file full_step_velocities.h
 * @brief Full-step velocities from the half-step state velocity Verlet keeps between steps.
 *
 * The stepper applies the second half kick of a step together with the first half kick of the
 * next (one pass over the particles per step, see GranularStepper::step), so after a step its
 * arrays hold v(t - dt/2) and omega(t - dt/2) beside the forces at t. The velocities at t are
 * v(t) = v(t - dt/2) + dt/2 (F(t)/m + g) and omega(t) = omega(t - dt/2) + dt/2 T(t)/I; this class
 * forms them on demand, per sphere or as whole arrays cached until the state changes.
 */
#include "dem/particles.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /** @brief Full-step velocities of a stepper's particles, computed on demand. */
  class FullStepVelocities
  {
  public:
    /**
     * @param[in] dt      time step [s]
     * @param[in] gravity gravity, world frame [m/s^2]
     */
    FullStepVelocities(double dt, const Eigen::Vector3d& gravity) : h_(0.5 * dt), gravity_(gravity) {}

    /** @brief Whether the stored velocities lag by half a step (true after the first step). */
    bool lagging() const noexcept { return lagging_; }

    /** @brief The state advanced by a step: velocities lag from now on, the caches are stale. */
    void on_step() noexcept
    {
      lagging_ = true;
      arrays_fresh_ = copy_fresh_ = false;
    }

    /** @brief Save or restore whether velocities lag; the caches are formed again on demand. */
    void checkpoint(StateArchive& a)
    {
      a(lagging_);
      on_rebuild();
    }

    /** @brief A neighbour rebuild happened (it may have permuted the particles): every cache is stale. */
    void on_rebuild() noexcept { arrays_fresh_ = copy_fresh_ = copy_static_fresh_ = false; }

    /** @brief Velocity of sphere i at the current time level [m/s]. */
    Eigen::Vector3d velocity(const Particles& p, std::uint32_t i) const noexcept
    {
      Eigen::Vector3d v = p.velocity_world[i];
      if (lagging_)
        v += (h_ * p.inv_mass[i]) * p.force_world[i] + h_ * gravity_;
      return v;
    }

    /** @brief Spin of sphere i at the current time level [rad/s]. */
    Eigen::Vector3d omega(const Particles& p, std::uint32_t i) const noexcept
    {
      Eigen::Vector3d w = p.omega_world[i];
      if (lagging_)
        w += (h_ * p.inv_inertia[i]) * p.torque_world[i];
      return w;
    }

    /** @brief All velocities at the current time level [m/s]; formed once per step. */
    const std::vector<Eigen::Vector3d>& velocity_world(const Particles& p) const
    {
      if (!lagging_)
        return p.velocity_world;
      fill_arrays(p);
      return v_;
    }

    /** @brief All spins at the current time level [rad/s]; formed once per step. */
    const std::vector<Eigen::Vector3d>& omega_world(const Particles& p) const
    {
      if (!lagging_)
        return p.omega_world;
      fill_arrays(p);
      return w_;
    }

    /**
     * @brief A whole Particles with full-step velocities (p itself before the first step). The
     * copy is refreshed once per step; radii, masses and ids only after a rebuild.
     */
    const Particles& particles(const Particles& p) const;

  private:
    void fill_arrays(const Particles& p) const;

    double          h_;
    Eigen::Vector3d gravity_;
    bool            lagging_ = false;
    // Caches of a const view of the state; on_step()/on_rebuild() mark them stale.
    mutable std::vector<Eigen::Vector3d> v_, w_;
    mutable Particles                    copy_;
    mutable bool arrays_fresh_ = false, copy_fresh_ = false, copy_static_fresh_ = false;
  };
} // namespace pdamp::dem
