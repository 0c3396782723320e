#pragma once
/**
 * @file coulomb_sliding.h
 * @brief Olson's tangential law, eq. 13: always sliding, F_S = -mu |F_N| v_t/|v_t|.
 */
#include "dem/contact_kinematics.h"
#include "dem/parameters.h"

#include <cmath>

namespace pdamp::dem
{
  /** @brief Coulomb sliding holds no per-contact state. */
  struct CoulombHistory
  {
  };

  /** @brief Eq. 13 on the relative tangential velocity of the contact points (spin included). */
  class CoulombSliding
  {
  public:
    using History = CoulombHistory;

    /** @param[in] m material (friction) */
    CoulombSliding(const MaterialParameters& m, ContactKind, double) : mu_(m.friction) {}

    /** @brief Tangential force; zero when v_t = 0 (eq. 13 leaves the sign undefined there). */
    Eigen::Vector3d force(const PairKinematics& k, const NormalForce& n, History&) const noexcept
    {
      const double vt2 = k.v_t.squaredNorm();
      if (vt2 == 0.0)
        return Eigen::Vector3d::Zero();
      return (-mu_ * std::abs(n.force) / std::sqrt(vt2)) * k.v_t; // eq. 13
    }

    /** @brief No tangential spring, nothing stored [J]. */
    double stored_energy(double, double, const History&) const noexcept { return 0.0; }

  private:
    double mu_;
  };
} // namespace pdamp::dem
