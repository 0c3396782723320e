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
    if (node_deflection.size() != 0 && (node_deflection.rows() != node_x.size() || node_deflection.cols() != n))
      throw std::invalid_argument("structure system of model '" + model +
                                  "': node deflection map has the wrong size");
    if (!mass.allFinite() || !damping.allFinite() || !stiffness.allFinite() ||
        !drive.allFinite() || !attachment.allFinite() || !base_influence.allFinite() ||
        !attachment_rest_world.allFinite() ||
        !node_x.allFinite() || !node_deflection.allFinite())
      throw std::invalid_argument("structure system of model '" + model +
                                  "': non-finite entries");
  }
} // namespace pdamp::fem
