#include "fem/linear_system.h"

#include <stdexcept>

namespace pdamp::fem
{
  void LinearSystem::validate() const
  {
    const Eigen::Index n = mass.rows();
    if (n < 1 || mass.cols() != n || damping.rows() != n || damping.cols() != n ||
        stiffness.rows() != n || stiffness.cols() != n || drive.size() != n ||
        attachment.cols() != n || base_influence.size() != n)
      throw std::invalid_argument("structure system of model '" + model +
                                  "': matrix and vector sizes disagree");
    if (!mass.allFinite() || !damping.allFinite() || !stiffness.allFinite() ||
        !drive.allFinite() || !attachment.allFinite() || !base_influence.allFinite() ||
        !attachment_rest_world.allFinite())
      throw std::invalid_argument("structure system of model '" + model +
                                  "': non-finite entries");
  }
} // namespace pdamp::fem
