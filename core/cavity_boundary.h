#pragma once
/**
 * @file cavity_boundary.h
 * @brief The coupling boundary (docs/code-structure.md section 1): two plain structs.
 * `CavityMotion` goes from the structure (or a prescribed motion) to the DEM walls;
 * `CavityWrench` goes back. DEM never sees beam unknowns, the structure models never see
 * particles.
 *
 * Reference point: the cavity's inside centre. Cavity frame: x along the beam, y across it,
 * z up (the vibration direction) when the structure is at rest; world frame likewise.
 */
#include <Eigen/Core>

namespace pdamp
{
  /** @brief Rigid-body state of the cavity at one instant (world frame, SI). */
  struct CavityMotion
  {
    Eigen::Vector3d position_world         = Eigen::Vector3d::Zero();     ///< inside centre [m]
    Eigen::Matrix3d rotation_world         = Eigen::Matrix3d::Identity(); ///< columns: cavity axes in world [-]
    Eigen::Vector3d velocity_world         = Eigen::Vector3d::Zero();     ///< of the inside centre [m/s]
    Eigen::Vector3d angular_velocity_world = Eigen::Vector3d::Zero();     ///< [rad/s]
    static constexpr bool checkpoint_bitwise = true; ///< copied bit for bit by core/state_archive.h
  };

  /** @brief Load the particles exert on the cavity (world frame, SI). */
  struct CavityWrench
  {
    Eigen::Vector3d force_world  = Eigen::Vector3d::Zero(); ///< [N]
    Eigen::Vector3d moment_world = Eigen::Vector3d::Zero(); ///< about the inside centre [N m]
    static constexpr bool checkpoint_bitwise = true; ///< copied bit for bit by core/state_archive.h
  };
} // namespace pdamp
