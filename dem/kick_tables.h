#pragma once
/**
 * @file kick_tables.h
 * @brief Per-component kick factors of the flat step loop (dem/step_kernels.h).
 *
 * The kick-drift loop walks the particle arrays as 3 n contiguous doubles, so it needs kick/m_i,
 * kick/I_i and kick g repeated for each component (particle-major). They change only when the
 * kick changes (the first step's half kick, then whole kicks) or the particles are permuted.
 */
#include "dem/particles.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pdamp::dem
{
  /** @brief kick/m, kick/I and kick g per component (3 n doubles each, particle-major). */
  class KickTables
  {
  public:
    /** @brief Whether the tables hold `kick` [s] for n particles. */
    bool hold(std::size_t n, double kick) const noexcept { return per_mass_.size() == 3 * n && kick_ == kick; }

    /**
     * @brief Fill the tables for the particles in their current order.
     * @param[in] p       particles (inverse masses and inertias)
     * @param[in] gravity gravity, world frame [m/s^2]
     * @param[in] kick    the velocity kick's duration [s], > 0
     */
    void refresh(const Particles& p, const Eigen::Vector3d& gravity, double kick);

    /** @brief Mark stale (after a permutation of the particles). */
    void invalidate() noexcept { kick_ = 0.0; }

    /** @brief kick / m per component [s/kg]. */
    const double* per_mass() const noexcept { return per_mass_.data(); }

    /** @brief kick / I per component [s/(kg m^2)]. */
    const double* per_inertia() const noexcept { return per_inertia_.data(); }

    /** @brief kick g per component [m/s]. */
    const double* gravity() const noexcept { return gravity_.data(); }

  private:
    std::vector<double> per_mass_, per_inertia_, gravity_;
    double              kick_ = 0.0; // the kick the tables hold [s]; 0 = stale
  };
} // namespace pdamp::dem
