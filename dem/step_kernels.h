#pragma once
/**
 * @file step_kernels.h
 * @brief The per-particle loops of a DEM step, on the particle arrays seen as flat doubles.
 *
 * In a shaken bed (a granular gas) these loops, not the contact arithmetic, decide the cost of a
 * step: they touch every particle while only a few are in contact. They live in their own
 * translation unit so that, on x86-64 with GCC, each is compiled twice (generic and AVX2) and the
 * loader picks the one the CPU runs (function multi-versioning); results are the same bit for bit
 * (no FMA contraction, the same operations in the same order).
 */
#include <cstddef>

namespace pdamp::dem::kernels
{
  /**
   * @brief One velocity-Verlet kick and drift on n3 = 3 n doubles (particle-major x, y, z):
   * v += a_im f + g_k, w += a_ii t, x += dt v, then f = t = 0 for the next force sum.
   * @param[in] a_im kick / m per component [s/kg]
   * @param[in] a_ii kick / I per component [s/(kg m^2)]
   * @param[in] g_k  kick g per component [m/s]
   * The arrays must not overlap.
   */
  void kick_drift_reset(std::size_t n3, double dt, const double* a_im, const double* a_ii, const double* g_k,
                        double* x, double* v, double* w, double* f, double* t) noexcept;

  /**
   * @brief Largest squared displacement relative to the cavity, max_i |dt v_i - dc|^2, over n
   * particles (v: 3 n doubles) [m^2]; @p sum receives the sum of the same squares, which keeps a
   * NaN that the maximum would drop.
   */
  double max_relative_displacement_squared(std::size_t n, double dt, const double* v, const double dc[3],
                                           double& sum) noexcept;
} // namespace pdamp::dem::kernels
