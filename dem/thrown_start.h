#pragma once
/**
 * @file thrown_start.h
 * @brief The thrown start of a fill (a coupled point's `time/start = thrown`, a characterised
 * cell's thrown branch): every sphere given one velocity up along the cavity's z, enough to lift
 * the fill's top to half the free height above it, v = sqrt(g h_free). A start well inside the
 * bouncing regime, far from resting or riding along, so that a state with two branches can
 * show the other.
 */
#include "core/constants.h"
#include "dem/stepper.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace pdamp::dem
{
  /** @brief The thrown start's velocity for `fill` as it is now (world frame) [m/s]. */
  inline Eigen::Vector3d thrown_start_velocity(const DemStepper& fill)
  {
    const ParticleView     v      = fill.view();
    const BoxCavity&       cavity = fill.cavity();
    const Eigen::Matrix3d& R      = cavity.motion().rotation_world;
    double                 top    = -cavity.half_size().z();
    for (std::uint32_t i = 0; i < v.size(); ++i)
      top = std::max(top, (R.transpose() * (v.position_world[i] - cavity.motion().position_world)).z() + v.radius[i]);
    const double free_height = std::max(0.0, cavity.half_size().z() - top);
    return R.col(2) * std::sqrt(gravity * free_height);
  }
} // namespace pdamp::dem
