#include "dem/contact_kernels.h"

#include "dem/contact_chunk.h"
#include "dem/contact_laws.h"
#include "dem/kernel_clones.h"

#include <cmath>

namespace pdamp::dem
{
  PDAMP_KERNEL_CLONES
  void pair_kinematics(ContactChunk& c, const std::size_t n) noexcept
  {
    // The expressions of the per-contact loop before the chunks (Eigen's dot and norm sum
    // (x + y) + z), so the bits are those.
    for (std::size_t k = 0; k < n; ++k)
    {
      const double dist = std::sqrt(c.r2[k]);
      const double nx = c.d[0][k] / dist, ny = c.d[1][k] / dist, nz = c.d[2][k] / dist;
      const double vx = c.v_rel[0][k], vy = c.v_rel[1][k], vz = c.v_rel[2][k];
      const double wx = c.spin[0][k], wy = c.spin[1][k], wz = c.spin[2][k];
      const double v_n = (vx * nx + vy * ny) + vz * nz;
      c.overlap[k]     = c.reach[k] - dist; // eq. 1
      c.v_n[k]         = v_n;
      c.normal[0][k]   = nx;
      c.normal[1][k]   = ny;
      c.normal[2][k]   = nz;
      c.v_t[0][k]      = (vx - v_n * nx) + (ny * wz - nz * wy);
      c.v_t[1][k]      = (vy - v_n * ny) + (nz * wx - nx * wz);
      c.v_t[2][k]      = (vz - v_n * nz) + (nx * wy - ny * wx);
    }
  }

  PDAMP_KERNEL_CLONES
  void pair_results(ContactChunk& c, const std::size_t n) noexcept
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      const double nx = c.normal[0][k], ny = c.normal[1][k], nz = c.normal[2][k];
      const double tx = c.f_t[0][k], ty = c.f_t[1][k], tz = c.f_t[2][k];
      const double f_n       = c.f_n[k];
      c.normal_force[0][k]   = f_n * nx;
      c.normal_force[1][k]   = f_n * ny;
      c.normal_force[2][k]   = f_n * nz;
      c.force[0][k]          = f_n * nx + tx;
      c.force[1][k]          = f_n * ny + ty;
      c.force[2][k]          = f_n * nz + tz;
      c.n_cross_f_t[0][k]    = ny * tz - nz * ty;
      c.n_cross_f_t[1][k]    = nz * tx - nx * tz;
      c.n_cross_f_t[2][k]    = nx * ty - ny * tx;
    }
  }

  // The laws are copied into locals: their constants are then visibly loop-invariant (a store
  // into the chunk's doubles could otherwise alias a member of a law held by reference).
  PDAMP_KERNEL_CLONES
  void chunk_forces(const HertzTsujiNormal& normal_law, const MindlinTangential& tangential_law, ContactChunk& c,
                    const std::size_t n) noexcept
  {
    const HertzTsujiNormal  normal     = normal_law;
    const MindlinTangential tangential = tangential_law;
    for (std::size_t k = 0; k < n; ++k)
    {
      normal.lane(c, k);
      tangential.lane(c, k);
    }
  }

  PDAMP_KERNEL_CLONES
  void chunk_forces(const OlsonViscoelasticNormal& normal_law, const CoulombSliding& tangential_law, ContactChunk& c,
                    const std::size_t n) noexcept
  {
    const OlsonViscoelasticNormal normal     = normal_law;
    const CoulombSliding          tangential = tangential_law;
    if (normal.exact_increment())
      for (std::size_t k = 0; k < n; ++k)
      {
        normal.lane<true>(c, k);
        tangential.lane(c, k);
      }
    else
      for (std::size_t k = 0; k < n; ++k)
      {
        normal.lane<false>(c, k);
        tangential.lane(c, k);
      }
  }
} // namespace pdamp::dem
