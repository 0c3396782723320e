#pragma once
/**
 * @file coulomb_sliding.h
 * @brief Olson's tangential law, eq. 13: always sliding, F_S = -mu |F_N| v_t/|v_t|.
 */
#include "dem/contact_chunk.h"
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
      Eigen::Vector3d F;
      lane(k.v_t.x(), k.v_t.y(), k.v_t.z(), n.force, F.x(), F.y(), F.z());
      return F;
    }

    /** @brief Lane k of a chunk: c.f_t from c.v_t and c.f_n (dem/contact_kernels.h). */
    void lane(ContactChunk& c, const std::size_t k) const noexcept
    {
      lane(c.v_t[0][k], c.v_t[1][k], c.v_t[2][k], c.f_n[k], c.f_t[0][k], c.f_t[1][k], c.f_t[2][k]);
    }

    /** @brief No state to move between a history and a chunk. */
    static void load_state(const History&, ContactChunk&, std::size_t) noexcept {}
    static void store_state(History&, const ContactChunk&, std::size_t) noexcept {} ///< @copydoc load_state

    /** @brief No tangential spring, nothing stored [J]. */
    double stored_energy(double, double, const History&) const noexcept { return 0.0; }

  private:
    /// Eq. 13 for one contact, branch-free (a select, not a jump, picks the v_t = 0 case).
    void lane(const double vx, const double vy, const double vz, const double f_n, double& Fx, double& Fy,
              double& Fz) const noexcept
    {
      const double vt2     = (vx * vx + vy * vy) + vz * vz;
      const bool   sliding = vt2 != 0.0;
      const double speed   = std::sqrt(sliding ? vt2 : 1.0);
      const double factor  = -mu_ * std::abs(f_n) / speed; // eq. 13
      Fx                   = sliding ? factor * vx : 0.0;
      Fy                   = sliding ? factor * vy : 0.0;
      Fz                   = sliding ? factor * vz : 0.0;
    }

    double mu_;
  };
} // namespace pdamp::dem
