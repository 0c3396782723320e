#include "dem/parameters.h"

#include "core/invalid_parameter.h"
#include "dem/contact_law_registry.h"

#include <cmath>

namespace pdamp::dem
{
  void ParticlesParameters::validate() const
  {
    if (!(diameter > 0.0) || !std::isfinite(diameter))
      reject_parameter("particles/diameter", diameter, "must be a positive length");
    if (!(rigid_below >= 0.0 && rigid_below <= 1.0))
      reject_parameter("particles/rigid_below", rigid_below,
                       "must lie in [0, 1]: at a cavity acceleration of 1 g the fill can lift off");
    if (!(skin >= 0.0 && skin <= 10.0))
      reject_parameter("particles/skin", skin, "must lie in [0, 10] (a fraction of the largest diameter)");
  }

  void MaterialParameters::validate() const
  {
    if (!(density > 0.0))
      reject_parameter("material/density", density, "must be positive");
    if (!(poisson > -1.0 && poisson < 0.5))
      reject_parameter("material/poisson", poisson, "must lie in (-1, 0.5)");
    if (!(E0 > 0.0))
      reject_parameter("material/E0", E0, "must be positive");
    if (!(E1 >= 0.0))
      reject_parameter("material/E1", E1, "must not be negative");
    if (!(tau1 > 0.0))
      reject_parameter("material/tau1", tau1, "must be positive");
    if (!(friction >= 0.0))
      reject_parameter("material/friction", friction, "must not be negative");
    if (find_contact_law(contact_law) == nullptr)
    {
      const std::string why = "must be " + contact_law_keywords(" or ");
      reject_parameter("material/contact_law", contact_law, why.c_str());
    }
    if (!(youngs_modulus > 0.0))
      reject_parameter("material/youngs_modulus", youngs_modulus, "must be positive");
    if (!(restitution > 0.0 && restitution <= 1.0))
      reject_parameter("material/restitution", restitution, "must lie in (0, 1]");
  }

  void ImpactParameters::validate() const
  {
    if (!(speed > 0.0))
      reject_parameter("impact/speed", speed, "must be positive");
    if (!(angle_deg >= 0.0 && angle_deg < 90.0))
      reject_parameter("impact/angle_deg", angle_deg, "must lie in [0, 90)");
  }

  void ShakeParameters::validate() const
  {
    if (!(amplitude >= 0.0))
      reject_parameter("shake/amplitude", amplitude, "must not be negative");
    if (!(frequency > 0.0))
      reject_parameter("shake/frequency", frequency, "must be positive");
    if (!(duration > 0.0))
      reject_parameter("shake/duration", duration, "must be positive");
    if (!(sample_interval > 0.0))
      reject_parameter("shake/sample_interval", sample_interval, "must be positive");
    if (!(snapshot_interval >= 0.0))
      reject_parameter("shake/snapshot_interval", snapshot_interval, "must not be negative");
    if (!(window > 0.0 && window <= duration))
      reject_parameter("shake/window", window, "must lie in (0, shake/duration]");
  }
} // namespace pdamp::dem
