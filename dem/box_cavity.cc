#include "dem/box_cavity.h"

#include "core/invalid_parameter.h"

namespace pdamp::dem
{
  BoxCavity::BoxCavity(const Eigen::Vector3d& inside_size, const pdamp::CavityMotion& motion)
    : half_size_(0.5 * inside_size), motion_(motion), previous_position_world_(motion.position_world)
  {
    if (!(inside_size.minCoeff() > 0.0))
      pdamp::reject_parameter("cavity size", inside_size.minCoeff(), "must be positive");
  }
} // namespace pdamp::dem
