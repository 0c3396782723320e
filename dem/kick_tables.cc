#include "dem/kick_tables.h"

namespace pdamp::dem
{
  void KickTables::refresh(const Particles& p, const Eigen::Vector3d& gravity, const double kick)
  {
    const std::size_t n = p.size();
    per_mass_.resize(3 * n);
    per_inertia_.resize(3 * n);
    gravity_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
      {
        per_mass_[3 * i + a]    = kick * p.inv_mass[i];
        per_inertia_[3 * i + a] = kick * p.inv_inertia[i];
        gravity_[3 * i + a]     = kick * gravity[a];
      }
    kick_ = kick;
  }
} // namespace pdamp::dem
