#include "dem/step_kernels.h"
#include "dem/kernel_clones.h"

#include <algorithm>
#include <cstring>

namespace pdamp::dem::kernels
{
  namespace
  {
    // Four doubles as one value (GCC/Clang vector extension): AVX2 registers in the AVX2 clone,
    // pairs of SSE2 registers in the generic one.
    typedef double v4d __attribute__((vector_size(32)));
    typedef long long v4i __attribute__((vector_size(32)));
  } // namespace

  PDAMP_KERNEL_CLONES
  void kick_drift_reset(const std::size_t n3, const double dt, const double* __restrict a_im,
                        const double* __restrict a_ii, const double* __restrict g_k, double* __restrict x,
                        double* __restrict v, double* __restrict w, double* __restrict f,
                        double* __restrict t) noexcept
  {
    for (std::size_t k = 0; k < n3; ++k)
    {
      v[k] += a_im[k] * f[k] + g_k[k];
      w[k] += a_ii[k] * t[k];
      x[k] += dt * v[k];
      f[k] = 0.0;
      t[k] = 0.0;
    }
  }

  PDAMP_KERNEL_CLONES
  double max_relative_displacement_squared(const std::size_t n, const double dt, const double* __restrict v,
                                           const double dc[3], double& sum) noexcept
  {
    // Blocks of four particles = twelve doubles = three vectors a, b, c holding
    // (x0 y0 z0 x1) (y1 z1 x2 y2) (z2 x3 y3 z3); the squares are regrouped by particle with
    // shuffles, so each vector lane finishes one particle's |u|^2 = (ux^2 + uy^2) + uz^2, summed in
    // the same order as the scalar tail.
    const v4d   dca = {dc[0], dc[1], dc[2], dc[0]}, dcb = {dc[1], dc[2], dc[0], dc[1]},
              dcc = {dc[2], dc[0], dc[1], dc[2]};
    v4d         m4 = {0.0, 0.0, 0.0, 0.0}, s4 = {0.0, 0.0, 0.0, 0.0};
    std::size_t i  = 0;
    for (; i + 4 <= n; i += 4)
    {
      v4d va, vb, vc; // unaligned loads
      std::memcpy(&va, v + 3 * i, sizeof va);
      std::memcpy(&vb, v + 3 * i + 4, sizeof vb);
      std::memcpy(&vc, v + 3 * i + 8, sizeof vc);
      const v4d ua = dt * va - dca, ub = dt * vb - dcb, uc = dt * vc - dcc;
      const v4d     qa = ua * ua, qb = ub * ub, qc = uc * uc;
      // Lanes 0..3 of ab are qa, 4..7 qb; of bc, qb then qc.
      const v4d qx = __builtin_shuffle(__builtin_shuffle(qa, qb, v4i{0, 3, 6, 0}), qc, v4i{0, 1, 2, 5}); // x0 x1 x2 x3
      const v4d qy = __builtin_shuffle(__builtin_shuffle(qa, qb, v4i{1, 4, 7, 0}), qc, v4i{0, 1, 2, 6}); // y0 y1 y2 y3
      const v4d qz = __builtin_shuffle(__builtin_shuffle(qa, qb, v4i{2, 5, 0, 0}), qc, v4i{0, 1, 4, 7}); // z0 z1 z2 z3
      const v4d d2 = (qx + qy) + qz;
      m4           = d2 > m4 ? d2 : m4;
      s4 += d2;
    }
    double s2 = std::max(std::max(m4[0], m4[1]), std::max(m4[2], m4[3]));
    double s  = (s4[0] + s4[1]) + (s4[2] + s4[3]);
    for (; i < n; ++i)
    {
      const double* vi = v + 3 * i;
      const double  ux = dt * vi[0] - dc[0], uy = dt * vi[1] - dc[1], uz = dt * vi[2] - dc[2];
      const double  d2 = (ux * ux + uy * uy) + uz * uz;
      s2               = std::max(s2, d2);
      s += d2;
    }
    sum = s;
    return s2;
  }
} // namespace pdamp::dem::kernels
