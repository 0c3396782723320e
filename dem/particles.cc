#include "dem/particles.h"

#include <cmath>
#include <stdexcept>

#include "dem/contact_kinematics.h"

namespace pdamp::dem
{
  void Particles::add(const Eigen::Vector3d& position_w, const Eigen::Vector3d& velocity_w,
                      double r, double density)
  {
    if (!(r > 0.0) || !(density > 0.0))
      throw std::invalid_argument("Particles::add: radius and density must be positive");
    const double m = density * 4.0 / 3.0 * pi * r * r * r;
    id.push_back(size());
    position_world.push_back(position_w);
    velocity_world.push_back(velocity_w);
    omega_world.push_back(Eigen::Vector3d::Zero());
    force_world.push_back(Eigen::Vector3d::Zero());
    torque_world.push_back(Eigen::Vector3d::Zero());
    radius.push_back(r);
    inv_mass.push_back(1.0 / m);
    // Solid sphere, I = 2/5 m R^2 (docs/design.md section 2).
    inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  }

  namespace
  {
    template <typename T>
    void apply(std::vector<T>& a, const std::vector<std::uint32_t>& new_to_old)
    {
      std::vector<T> b(a.size());
      for (std::size_t k = 0; k < a.size(); ++k)
        b[k] = a[new_to_old[k]];
      a.swap(b);
    }
  } // namespace

  void Particles::permute(const std::vector<std::uint32_t>& new_to_old)
  {
    if (new_to_old.size() != radius.size())
      throw std::invalid_argument("Particles::permute: permutation has the wrong length");
    apply(position_world, new_to_old);
    apply(velocity_world, new_to_old);
    apply(omega_world, new_to_old);
    apply(force_world, new_to_old);
    apply(torque_world, new_to_old);
    apply(radius, new_to_old);
    apply(inv_mass, new_to_old);
    apply(inv_inertia, new_to_old);
    apply(id, new_to_old);
  }
} // namespace pdamp::dem
