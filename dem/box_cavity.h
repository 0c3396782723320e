#pragma once
/**
 * @file box_cavity.h
 * @brief The six flat rigid faces of the box cavity (docs/design.md sections 1-2), moving as one
 * rigid body.
 *
 * Cavity frame: origin at the inside centre, faces at +-half_size along its axes. Wall ids:
 * 0 = -x, 1 = +x, 2 = -y, 3 = +y, 4 = -z (floor), 5 = +z (lid).
 */
#include "core/cavity_boundary.h"
#include "core/state_archive.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace pdamp::dem
{
  /** @brief Geometry and current rigid-body state of the cavity. */
  class BoxCavity
  {
  public:
    /**
     * @param[in] inside_size inside dimensions along the cavity x, y, z axes [m], all > 0
     * @param[in] motion      initial pose and velocity
     */
    BoxCavity(const Eigen::Vector3d& inside_size, const pdamp::CavityMotion& motion);

    /** @brief Set the state at the new time level; keeps the previous position for the ledger. */
    void move_to(const pdamp::CavityMotion& motion) noexcept
    {
      previous_position_world_ = motion_.position_world;
      motion_                  = motion;
    }

    /** @brief Put the cavity in a state without a step between (no displacement this step). */
    void place_at(const pdamp::CavityMotion& motion) noexcept
    {
      motion_                  = motion;
      previous_position_world_ = motion.position_world;
    }

    /** @brief Current state. */
    const pdamp::CavityMotion& motion() const noexcept { return motion_; }

    /** @brief Inside centre at the previous time level [m]. */
    const Eigen::Vector3d& previous_position_world() const noexcept { return previous_position_world_; }

    /** @brief Half the inside dimensions [m]. */
    const Eigen::Vector3d& half_size() const noexcept { return half_size_; }

    /** @brief World point -> cavity frame [m]. */
    Eigen::Vector3d to_cavity(const Eigen::Vector3d& x_world) const noexcept
    {
      return motion_.rotation_world.transpose() * (x_world - motion_.position_world);
    }

    /** @brief Velocity of the cavity's material point at x (world frame) [m/s]. */
    Eigen::Vector3d velocity_at(const Eigen::Vector3d& x_world) const noexcept
    {
      return motion_.velocity_world +
             motion_.angular_velocity_world.cross(x_world - motion_.position_world);
    }

    /** @brief Distance from the cavity-frame point p to wall w, > 0 inside [m]. */
    double distance(const Eigen::Vector3d& p_cavity, std::uint32_t w) const noexcept
    {
      const int    axis = static_cast<int>(w / 2);
      const double side = (w % 2 == 0) ? -1.0 : 1.0;
      return half_size_[axis] - side * p_cavity[axis];
    }

    /** @brief Unit normal of wall w pointing into the cavity, cavity frame [-]. */
    static Eigen::Vector3d inward_normal(std::uint32_t w) noexcept
    {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[static_cast<int>(w / 2)] = (w % 2 == 0) ? 1.0 : -1.0;
      return n;
    }

    /** @brief Save or restore the motion (the size is the case's: checked equal). */
    void checkpoint(StateArchive& a)
    {
      a.expect_equal(half_size_, "cavity size");
      a(motion_, previous_position_world_);
    }

  private:
    Eigen::Vector3d     half_size_;
    pdamp::CavityMotion motion_;
    Eigen::Vector3d     previous_position_world_;
  };
} // namespace pdamp::dem
