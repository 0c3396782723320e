#include "fem/carried_body.h"

#include "core/invalid_parameter.h"

#include <cmath>

namespace pdamp::fem
{
  Eigen::Vector3d box_inertia_per_mass(const CavityParameters& cavity)
  {
    const double l = cavity.length, w = cavity.width, h = cavity.height;
    return {(w * w + h * h) / 12.0, (l * l + h * h) / 12.0, (l * l + w * w) / 12.0};
  }

  void carry_rigid_body(LinearSystem& s, const double mass, const Eigen::Vector3d& inertia_per_mass)
  {
    if (!(mass >= 0.0) || !std::isfinite(mass))
      reject_parameter("added mass", mass, "must be finite and not negative");
    Eigen::Matrix<double, 6, 1> d;
    d << mass, mass, mass, mass * inertia_per_mass;
    const Eigen::MatrixXd added = s.attachment.transpose() * d.asDiagonal() * s.attachment;
    s.mass += 0.5 * (added + added.transpose());
    s.validate();
  }
} // namespace pdamp::fem
