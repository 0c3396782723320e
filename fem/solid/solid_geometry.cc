#include "fem/solid/solid_geometry.h"

#include "core/invalid_parameter.h"

#include <algorithm>
#include <cmath>

namespace pdamp::fem
{
  Footprint cavity_footprint(const BeamParameters& beam, const CavityParameters& cavity)
  {
    const double t  = cavity_wall_thickness;
    const double xc = beam.length - cavity.setback;
    Footprint    f;
    f.x_min = xc - 0.5 * cavity.length - t;
    f.x_max = xc + 0.5 * cavity.length + t;
    // Flush with the free end when the gap would be thinner than a wall (solid_geometry.h).
    if (beam.length - f.x_max < t)
      f.x_max = beam.length;
    f.y_max = std::min(0.5 * cavity.width + t, 0.5 * beam.width);
    f.y_min = -f.y_max;
    if (!(f.x_min > 0.0) || !(f.x_max > f.x_min))
      reject_parameter("cavity/setback", cavity.setback,
                       "the cavity footprint must lie on the beam's top face");
    return f;
  }

  Eigen::Vector3d cavity_centre(const BeamParameters& beam, const CavityParameters& cavity)
  {
    return {beam.length - cavity.setback, 0.0, 0.5 * beam.thickness + cavity.offset};
  }

  namespace
  {
    // Append n equal steps covering length.
    void add_steps(std::vector<double>& steps, const double length, const unsigned int n)
    {
      for (unsigned int i = 0; i < n; ++i)
        steps.push_back(length / n);
    }

    double sum(const std::vector<double>& v)
    {
      double s = 0.0;
      for (const double x : v)
        s += x;
      return s;
    }
  } // namespace

  SolidMeshLayout solid_mesh_layout(const BeamParameters& beam,
                                    const Footprint&      footprint,
                                    const unsigned int    refinement)
  {
    if (refinement > 6)
      reject_parameter("solid/refinement", refinement,
                       "must not exceed 6 (4096 x the base mesh's 51 cells)");
    const unsigned int split = 1u << refinement;
    // Base element length along x about half the width: aspect ratio ~4 against the
    // thickness, which Q2 elements handle without locking (measured in the convergence test).
    const unsigned int n_root =
      std::max(1u, static_cast<unsigned int>(std::ceil(footprint.x_min / (0.5 * beam.width))));
    SolidMeshLayout l;
    // Root part graded geometrically towards the clamp (ratio solid_root_grading per base
    // element): the bending moment is largest there and the clamp's restraint of the Poisson
    // contraction makes the stresses singular along the root edges, which dominates the
    // discretisation error of f1 on a uniform mesh.
    const double q     = solid_root_grading;
    const double first = footprint.x_min * (q - 1.0) / (std::pow(q, n_root) - 1.0);
    double       size  = first;
    for (unsigned int i = 0; i < n_root; ++i, size *= q)
      add_steps(l.x_steps, i + 1 < n_root ? size : footprint.x_min - sum(l.x_steps), split);
    add_steps(l.x_steps, footprint.x_max - footprint.x_min, split);
    if (footprint.x_max < beam.length)
      add_steps(l.x_steps, beam.length - footprint.x_max, split);
    const double side = footprint.y_min + 0.5 * beam.width;
    if (side > 0.0)
      add_steps(l.y_steps, side, split);
    add_steps(l.y_steps, footprint.y_max - footprint.y_min, split);
    if (side > 0.0)
      add_steps(l.y_steps, side, split);
    add_steps(l.z_steps, beam.thickness, split);
    return l;
  }
} // namespace pdamp::fem
