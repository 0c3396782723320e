#pragma once
/**
 * @file particles.h
 * @brief The spheres as structure-of-arrays (docs/code-structure.md section 4): one contiguous
 * array per quantity, indexed by std::uint32_t, plus a stable `id` that survives reordering.
 */
#include "core/state_archive.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /** @brief Spheres of one run; world frame, SI. Per-particle structs appear only at I/O. */
  struct Particles
  {
    std::vector<Eigen::Vector3d> position_world; ///< centre [m]
    std::vector<Eigen::Vector3d> velocity_world; ///< [m/s]
    std::vector<Eigen::Vector3d> omega_world;    ///< spin [rad/s]
    std::vector<Eigen::Vector3d> force_world;    ///< contact force of the current step; gravity is applied in the kick [N]
    std::vector<Eigen::Vector3d> torque_world;   ///< total torque about the centre [N m]
    std::vector<double>          radius;         ///< [m]
    std::vector<double>          inv_mass;       ///< 1/m [1/kg]
    std::vector<double>          inv_inertia;    ///< 1/I, solid sphere I = 2/5 m R^2 [1/(kg m^2)]
    std::vector<std::uint32_t>   id;             ///< stable identifier, 0..n-1 at creation [-]

    /** @brief Save or restore every array (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a(position_world, velocity_world, omega_world, force_world, torque_world, radius, inv_mass, inv_inertia, id);
    }

    /** @brief Number of spheres. */
    std::uint32_t size() const noexcept { return static_cast<std::uint32_t>(radius.size()); }

    /**
     * @brief Append a solid sphere at rest (no spin); its id is the current size.
     * @param[in] position_w centre, world frame [m]
     * @param[in] velocity_w velocity [m/s]
     * @param[in] r          radius [m], > 0
     * @param[in] density    [kg/m^3], > 0
     */
    void add(const Eigen::Vector3d& position_w, const Eigen::Vector3d& velocity_w, double r,
             double density);

    /** @brief Mass of sphere i [kg]. */
    double mass(std::uint32_t i) const noexcept { return 1.0 / inv_mass[i]; }
    /** @brief Mass of all the spheres [kg]. */
    double total_mass() const noexcept
    {
      double m = 0.0;
      for (std::uint32_t i = 0; i < size(); ++i)
        m += mass(i);
      return m;
    }

    /**
     * @brief Reorder all arrays: new index k holds what index new_to_old[k] held.
     * @param[in] new_to_old a permutation of 0..size()-1
     */
    void permute(const std::vector<std::uint32_t>& new_to_old);
  };
} // namespace pdamp::dem
