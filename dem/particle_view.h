#pragma once
/**
 * @file particle_view.h
 * @brief Read-only access to a stepper's particles at the current time level without copying
 * them: the stored arrays by reference, the full-step velocities formed only when asked
 * (full_step_velocities.h explains why they must be formed).
 */
#include "dem/full_step_velocities.h"
#include "dem/particles.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /**
   * @brief The particles of a stepper at time t (DemStepper::view()); world frame, SI. Valid
   * until the stepper's next step; the arrays are indexed as Particles (current order, `id` the
   * stable identifier). Velocities: velocity(i) and omega(i) per sphere, velocity_world() and
   * omega_world() for all (formed on the first call after a step).
   */
  class ParticleView
  {
  public:
    /**
     * @param[in] state the stepper's particles (velocities possibly at the half step)
     * @param[in] full  the stepper's full-step velocities of `state`
     */
    ParticleView(const Particles& state, const FullStepVelocities& full) noexcept
      : position_world(state.position_world),
        force_world(state.force_world),
        torque_world(state.torque_world),
        radius(state.radius),
        inv_mass(state.inv_mass),
        inv_inertia(state.inv_inertia),
        id(state.id),
        state_(&state),
        full_(&full)
    {}

    const std::vector<Eigen::Vector3d>& position_world; ///< centres [m]
    const std::vector<Eigen::Vector3d>& force_world;    ///< contact force at the last evaluation [N]
    const std::vector<Eigen::Vector3d>& torque_world;   ///< torque about the centre there [N m]
    const std::vector<double>&          radius;         ///< [m]
    const std::vector<double>&          inv_mass;       ///< 1/m [1/kg]
    const std::vector<double>&          inv_inertia;    ///< 1/I [1/(kg m^2)]
    const std::vector<std::uint32_t>&   id;             ///< stable identifier [-]

    /** @brief Number of spheres. */
    std::uint32_t size() const noexcept { return state_->size(); }

    /** @brief Mass of sphere i [kg]. */
    double mass(std::uint32_t i) const noexcept { return state_->mass(i); }

    /** @brief Mass of all the spheres [kg]. */
    double total_mass() const noexcept { return state_->total_mass(); }

    /** @brief Velocity of sphere i at time t [m/s]. */
    Eigen::Vector3d velocity(std::uint32_t i) const noexcept { return full_->velocity(*state_, i); }

    /** @brief Spin of sphere i at time t [rad/s]. */
    Eigen::Vector3d omega(std::uint32_t i) const noexcept { return full_->omega(*state_, i); }

    /** @brief Velocities of all spheres at time t [m/s]. */
    const std::vector<Eigen::Vector3d>& velocity_world() const { return full_->velocity_world(*state_); }

    /** @brief Spins of all spheres at time t [rad/s]. */
    const std::vector<Eigen::Vector3d>& omega_world() const { return full_->omega_world(*state_); }

  private:
    const Particles*          state_;
    const FullStepVelocities* full_;
  };
} // namespace pdamp::dem
