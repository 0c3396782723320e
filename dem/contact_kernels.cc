#include "dem/contact_kernels.h"

#include "dem/contact_chunk.h"
#include "dem/contact_laws.h"
#include "dem/contact_work.h"
#include "dem/kernel_clones.h"

#include <cmath>

namespace pdamp::dem
{
  PDAMP_KERNEL_CLONES
  void pair_kinematics(ContactChunk& c, const std::size_t n) noexcept
  {
    // The expressions of the per-contact formulas (Eigen's dot and norm sum (x + y) + z), so
    // the bits are those.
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
  void pair_results(ContactChunk& c, const std::size_t n, const double dt) noexcept
  {
    // The pair loop's ContactWorkSum::closed, lane by lane (its closed_halves).
    for (std::size_t k = 0; k < n; ++k)
    {
      const double nv[3] = {c.normal[0][k], c.normal[1][k], c.normal[2][k]};
      const double t[3]  = {c.f_t[0][k], c.f_t[1][k], c.f_t[2][k]};
      const double f_n   = c.f_n[k];
      const double f[3]  = {f_n * nv[0] + t[0], f_n * nv[1] + t[1], f_n * nv[2] + t[2]};
      const double tq[3] = {nv[1] * t[2] - nv[2] * t[1], nv[2] * t[0] - nv[0] * t[2], nv[0] * t[1] - nv[1] * t[0]};
      const double dx[3]  = {dt * c.v_rel[0][k], dt * c.v_rel[1][k], dt * c.v_rel[2][k]};
      const double dth[3] = {dt * c.spin[0][k], dt * c.spin[1][k], dt * c.spin[2][k]};
      const double fp[3]  = {c.prev_force[0][k], c.prev_force[1][k], c.prev_force[2][k]};
      const double np[3]  = {c.prev_normal[0][k], c.prev_normal[1][k], c.prev_normal[2][k]};
      ContactWorkSum::closed_halves(f, tq, f_n * c.v_n[k] * dt, c.was_touching[k] != 0.0, fp, np, c.prev_f_n[k], dx,
                                    dth, c.work_normal[k], c.work_tangential[k]);
      for (int a = 0; a < 3; ++a)
      {
        c.force[a][k]       = f[a];
        c.n_cross_f_t[a][k] = tq[a];
      }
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
