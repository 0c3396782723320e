#include "fem/tip_body.h"

#include "core/invalid_parameter.h"
#include "fem/carried_body.h"

#include <cmath>

namespace pdamp::fem
{
  Eigen::Matrix2d TipBody::mass_matrix() const
  {
    // Kinetic energy of the body in terms of (w', theta'), see tip_body.h.
    Eigen::Matrix2d m;
    m << mass, -mass * setback, -mass * setback,
      mass * (setback * setback + height * height) + rotary_inertia;
    return m;
  }

  Eigen::Matrix<double, 6, 2> TipBody::attachment_map() const
  {
    // Rotation vector of the section is (0, -theta, 0): a positive slope turns x towards z.
    Eigen::Matrix<double, 6, 2> a = Eigen::Matrix<double, 6, 2>::Zero();
    a(0, 1) = -height;  // x: -e theta
    a(2, 0) = 1.0;      // z: w - s theta
    a(2, 1) = -setback;
    a(4, 1) = -1.0;     // rotation about y
    return a;
  }

  void TipBody::validate() const
  {
    if (!(mass >= 0.0) || !std::isfinite(mass))
      reject_parameter("cavity/mass", mass, "tip body mass must be finite and not negative");
    if (!(rotary_inertia >= 0.0) || !std::isfinite(rotary_inertia))
      reject_parameter("cavity/rotary_inertia", rotary_inertia, "must be finite and not negative");
    if (!std::isfinite(setback) || !std::isfinite(height))
      reject_parameter("cavity/setback", setback, "tip body position must be finite");
  }

  TipBody cavity_tip_body(const BeamParameters&   beam,
                          const CavityParameters& cavity,
                          const double            added_mass,
                          const bool              include_rotary_inertia)
  {
    if (!(added_mass >= 0.0) || !std::isfinite(added_mass))
      reject_parameter("added mass", added_mass, "must be finite and not negative");
    TipBody body;
    body.mass    = cavity.mass + added_mass;
    body.setback = cavity.setback;
    body.height  = 0.5 * beam.thickness + cavity.offset;
    if (include_rotary_inertia)
      body.rotary_inertia = body.mass * box_inertia_per_mass(cavity).y();
    return body;
  }
} // namespace pdamp::fem
