// The flat per-particle loops of a DEM step (dem/step_kernels.h) against the plain per-particle
// formulas they replace. Both are exact IEEE sequences of the same operations in the same order,
// so the comparison is for equality, not within a tolerance; whichever clone (generic or AVX2)
// the loader picked on this machine is the one tested.
#include "dem/step_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{
  std::vector<double> random_values(std::size_t n, unsigned seed, double scale)
  {
    std::mt19937                           gen(seed);
    std::uniform_real_distribution<double> u(-scale, scale);
    std::vector<double>                    a(n);
    for (double& x : a)
      x = u(gen);
    return a;
  }
} // namespace

TEST(StepKernels, KickDriftResetIsTheVelocityVerletUpdate)
{
  for (const std::size_t n : {0u, 1u, 3u, 4u, 5u, 64u, 67u})
  {
    const std::size_t n3 = 3 * n;
    const double      dt = 5e-7;
    const auto a_im = random_values(n3, 1, 1e-3), a_ii = random_values(n3, 2, 1e2), g_k = random_values(n3, 3, 1e-6);
    auto x = random_values(n3, 4, 1e-3), v = random_values(n3, 5, 0.3), w = random_values(n3, 6, 50.0);
    auto f = random_values(n3, 7, 0.1), t = random_values(n3, 8, 1e-5);
    auto x0 = x, v0 = v, w0 = w, f0 = f, t0 = t;
    pdamp::dem::kernels::kick_drift_reset(n3, dt, a_im.data(), a_ii.data(), g_k.data(), x.data(), v.data(), w.data(),
                                          f.data(), t.data());
    for (std::size_t k = 0; k < n3; ++k)
    {
      const double v1 = v0[k] + (a_im[k] * f0[k] + g_k[k]);
      EXPECT_EQ(v[k], v1);
      EXPECT_EQ(w[k], w0[k] + a_ii[k] * t0[k]);
      EXPECT_EQ(x[k], x0[k] + dt * v1);
      EXPECT_EQ(f[k], 0.0);
      EXPECT_EQ(t[k], 0.0);
    }
  }
}

TEST(StepKernels, LargestRelativeDisplacementOverAnyCount)
{
  const double dt = 5e-7, dc[3] = {1e-8, -2e-8, 3e-8};
  // Counts around the block of four, and the fastest particle in every position, tail included.
  for (const std::size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 64u, 66u})
    for (std::size_t fastest = 0; fastest < n; ++fastest)
    {
      auto v = random_values(3 * n, static_cast<unsigned>(n), 0.2);
      v[3 * fastest + 1] = 5.0;
      double expect_max = 0.0, expect_sum = 0.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        const double ux = dt * v[3 * i] - dc[0], uy = dt * v[3 * i + 1] - dc[1], uz = dt * v[3 * i + 2] - dc[2];
        const double d2 = (ux * ux + uy * uy) + uz * uz;
        expect_max      = std::max(expect_max, d2);
        expect_sum += d2;
      }
      double     sum = 0.0;
      const auto s2  = pdamp::dem::kernels::max_relative_displacement_squared(n, dt, v.data(), dc, sum);
      EXPECT_EQ(s2, expect_max) << n << " particles, fastest " << fastest;
      // The sum only guards against NaN; its order of addition differs: 1e-14 relative is far
      // above the rounding of a few dozen positive terms and far below any real difference.
      EXPECT_NEAR(sum, expect_sum, 1e-14 * expect_sum);
    }
}

TEST(StepKernels, ANonFiniteVelocityIsNotDropped)
{
  const double dc[3] = {0.0, 0.0, 0.0};
  for (const std::size_t n : {3u, 4u, 9u})
    for (std::size_t bad = 0; bad < n; ++bad)
    {
      std::vector<double> v(3 * n, 0.1);
      v[3 * bad + 2] = std::nan("");
      double sum = 0.0;
      pdamp::dem::kernels::max_relative_displacement_squared(n, 5e-7, v.data(), dc, sum);
      EXPECT_FALSE(std::isfinite(sum)) << n << " particles, NaN in " << bad;
      v[3 * bad + 2] = INFINITY;
      pdamp::dem::kernels::max_relative_displacement_squared(n, 5e-7, v.data(), dc, sum);
      EXPECT_FALSE(std::isfinite(sum)) << n << " particles, inf in " << bad;
    }
}
