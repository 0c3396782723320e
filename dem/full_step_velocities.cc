#include "dem/full_step_velocities.h"

namespace pdamp::dem
{
  // The copy below names every array: a new one in Particles must be added there too.
  static_assert(sizeof(Particles) == 9 * sizeof(std::vector<double>), "Particles changed: update particles()");

  void FullStepVelocities::fill_arrays(const Particles& p) const
  {
    if (arrays_fresh_ && v_.size() == p.size())
      return;
    v_.resize(p.size());
    w_.resize(p.size());
    for (std::uint32_t i = 0; i < p.size(); ++i)
    {
      v_[i] = velocity(p, i);
      w_[i] = omega(p, i);
    }
    arrays_fresh_ = true;
  }

  const Particles& FullStepVelocities::particles(const Particles& p) const
  {
    if (!lagging_)
      return p;
    if (copy_fresh_ && copy_.size() == p.size())
      return copy_;
    // Radii, masses, inertias and ids change only by a permutation, which comes with a rebuild.
    if (!copy_static_fresh_ || copy_.size() != p.size())
    {
      copy_.radius      = p.radius;
      copy_.inv_mass    = p.inv_mass;
      copy_.inv_inertia = p.inv_inertia;
      copy_.id          = p.id;
      copy_static_fresh_ = true;
    }
    copy_.position_world = p.position_world;
    copy_.force_world    = p.force_world;
    copy_.torque_world   = p.torque_world;
    copy_.velocity_world.resize(p.size());
    copy_.omega_world.resize(p.size());
    for (std::uint32_t i = 0; i < p.size(); ++i)
    {
      copy_.velocity_world[i] = velocity(p, i);
      copy_.omega_world[i]    = omega(p, i);
    }
    copy_fresh_ = true;
    return copy_;
  }
} // namespace pdamp::dem
