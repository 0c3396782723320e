#include "fem/parameters.h"

#include "core/invalid_parameter.h"

namespace pdamp::fem
{
  void BeamParameters::validate() const
  {
    if (!(length > 0.0))
      reject_parameter("beam/length", length, "must be positive");
    if (!(width > 0.0))
      reject_parameter("beam/width", width, "must be positive");
    if (!(thickness > 0.0 && thickness < length))
      reject_parameter("beam/thickness", thickness, "must be positive and below beam/length");
    if (!(youngs_modulus > 0.0))
      reject_parameter("beam/youngs_modulus", youngs_modulus, "must be positive");
    if (!(poisson > -1.0 && poisson < 0.5))
      reject_parameter("beam/poisson", poisson, "must lie in (-1, 0.5)");
    if (!(density > 0.0))
      reject_parameter("beam/density", density, "must be positive");
    if (!(damping_ratio >= 0.0 && damping_ratio < 1.0))
      reject_parameter("beam/damping_ratio", damping_ratio, "must lie in [0, 1)");
    if (elements < 1)
      reject_parameter("beam/elements", elements, "must be at least 1");
  }

  void CavityParameters::validate() const
  {
    if (!(length > 0.0 && width > 0.0 && height > 0.0))
      reject_parameter("cavity/length", length, "cavity length, width and height must be positive");
    if (!(mass >= 0.0))
      reject_parameter("cavity/mass", mass, "must not be negative");
    if (!(offset >= 0.0))
      reject_parameter("cavity/offset", offset, "must not be negative");
    if (!(setback >= 0.0))
      reject_parameter("cavity/setback", setback, "must not be negative");
  }

  void StructureParameters::validate() const
  {
    if (!modes_auto && modes < 1)
      reject_parameter("structure/modes", modes, "must be at least 1");
    if (!(modes_tolerance > 0.0 && modes_tolerance < 1.0))
      reject_parameter("structure/modes_tolerance", modes_tolerance, "must lie between 0 and 1");
  }

  void SolidParameters::validate() const
  {
    if (degree < 1)
      reject_parameter("solid/degree", degree, "must be at least 1");
  }
} // namespace pdamp::fem
