#include "coupling/case_fill.h"

#include "core/constants.h"
#include "core/errors.h"
#include "dem/initial_fill.h"

#include <cmath>
#include <fstream>
#include <string>

namespace pdamp::coupling
{
  dem::Particles initial_fill(const CaseParameters& p)
  {
    const Eigen::Vector3d inside = inside_size(p);
    if (p.particles.start_file.empty())
    {
      try
      {
        return dem::random_fill(p.particles, p.material, inside);
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(e.what());
      }
    }
    std::ifstream in(p.particles.start_file);
    if (!in)
      throw UsageError("particles/start_file = " + p.particles.start_file + ": cannot read");
    dem::LammpsData data;
    try
    {
      data = dem::read_lammps_data(in);
    }
    catch (const std::runtime_error& e)
    {
      throw UsageError("particles/start_file = " + p.particles.start_file + ": " + e.what());
    }
    if (data.atoms.size() != p.particles.count)
      throw UsageError("particles/count = " + std::to_string(p.particles.count) + ": the start file " +
                       p.particles.start_file + " holds " + std::to_string(data.atoms.size()) + " spheres");
    dem::Particles particles = dem::particles_from_lammps(data, 0.5 * inside, false);
    // Every sphere inside the cavity, touching a wall at most (round-off of the file's 10 digits).
    for (std::uint32_t i = 0; i < particles.size(); ++i)
    {
      const double r = particles.radius[i];
      if ((particles.position_world[i].cwiseAbs() - 0.5 * inside).maxCoeff() > -r * (1.0 - 1e-6))
        throw UsageError("particles/start_file = " + p.particles.start_file + ": sphere " +
                         std::to_string(data.atoms[i].id) + " is not inside the " +
                         std::to_string(inside.x() * 1e3) + " x " + std::to_string(inside.y() * 1e3) + " x " +
                         std::to_string(inside.z() * 1e3) + " mm cavity (cavity/length, width, height)");
    }
    return particles;
  }

  double fill_mass(const CaseParameters& p)
  {
    const double d = p.particles.diameter;
    return p.particles.count * p.material.density * pi / 6.0 * d * d * d;
  }
} // namespace pdamp::coupling
