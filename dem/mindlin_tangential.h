#pragma once
/**
 * @file mindlin_tangential.h
 * @brief Mindlin tangential spring with Coulomb limit and tangential damping, as LAMMPS'
 * `tangential mindlin kt xgt mu` (pair_granular.cpp, 29Sep2021), the peers' law.
 */
#include "dem/contact_chunk.h"
#include "dem/contact_kinematics.h"
#include "dem/parameters.h"

#include <cmath>

namespace pdamp::dem
{
  /**
   * @brief Tangential displacement of one contact. Frame: that of the kinematics it is updated
   * with, world for particle-particle and cavity for particle-wall contacts
   * (docs/code-structure.md section 3).
   */
  struct MindlinHistory
  {
    Eigen::Vector3d spring = Eigen::Vector3d::Zero(); ///< accumulated tangential displacement [m]
    static constexpr bool checkpoint_bitwise = true; ///< copied bit for bit by core/state_archive.h
  };

  /**
   * @brief F_t = -k_t xi - eta_t v_t, k_t = 8 G* a, eta_t = x_gt eta_n with x_gt = sqrt(4 G* / E*)
   * (0.9075 for nu = 0.3, the peers' value), capped at mu |F_N|. Each step the spring is projected
   * onto the current tangent plane and rescaled to keep its magnitude (LAMMPS), then advanced by
   * v_t dt; at the cap it is reset to the value that gives the capped force (LAMMPS).
   */
  class MindlinTangential
  {
  public:
    using History = MindlinHistory;

    /**
     * @param[in] m    material (youngs_modulus, poisson, friction, wall_stiffness)
     * @param[in] kind contact kind
     * @param[in] dt   time step [s]
     */
    MindlinTangential(const MaterialParameters& m, ContactKind kind, double dt)
      : mu_(m.friction), dt_(dt)
    {
      const EffectiveModuli em = effective_moduli(m, kind);
      k_t_  = 8.0 * em.G_star;
      x_gt_ = std::sqrt(4.0 * em.G_star / (m.youngs_modulus * em.E_scale));
    }

    /** @brief Tangential force; updates the spring. */
    Eigen::Vector3d force(const PairKinematics& k, const NormalForce& n, History& h) const noexcept
    {
      Eigen::Vector3d  F;
      Eigen::Vector3d& xi = h.spring;
      lane(k.overlap, k.R_star, k.normal.x(), k.normal.y(), k.normal.z(), k.v_t.x(), k.v_t.y(), k.v_t.z(), n.force,
           n.damping, xi.x(), xi.y(), xi.z(), F.x(), F.y(), F.z());
      return F;
    }

    /** @brief Lane k of a chunk: c.f_t from its kinematics and c.f_n, c.eta_n; spring in slots 3-5. */
    void lane(ContactChunk& c, const std::size_t k) const noexcept
    {
      lane(c.overlap[k], c.R_star[k], c.normal[0][k], c.normal[1][k], c.normal[2][k], c.v_t[0][k], c.v_t[1][k],
           c.v_t[2][k], c.f_n[k], c.eta_n[k], c.state[3][k], c.state[4][k], c.state[5][k], c.f_t[0][k],
           c.f_t[1][k], c.f_t[2][k]);
    }

    /** @brief The spring into slots 3-5 of lane k. */
    static void load_state(const History& h, ContactChunk& c, const std::size_t k) noexcept
    {
      c.state[3][k] = h.spring.x();
      c.state[4][k] = h.spring.y();
      c.state[5][k] = h.spring.z();
    }

    /** @brief The spring back from slots 3-5 of lane k. */
    static void store_state(History& h, const ContactChunk& c, const std::size_t k) noexcept
    {
      h.spring = Eigen::Vector3d(c.state[3][k], c.state[4][k], c.state[5][k]);
    }

    /** @brief Spring energy 1/2 k_t |xi|^2 at the current contact radius [J]. */
    double stored_energy(double overlap, double R_star, const History& h) const noexcept
    {
      return 0.5 * k_t_ * std::sqrt(R_star * overlap) * h.spring.squaredNorm();
    }

  private:
    /**
     * The law for one contact (see the class comment), written once for the per-contact and the
     * chunk paths. Branch-free: both sides of each choice are computed first and a select keeps
     * one, which gives the same bits as the branches would (the divisors of the unused side are
     * replaced by 1 so that it stays finite). A division inside a conditional expression would
     * keep the compiler from vectorising: it may not speculate an operation that can trap.
     */
    void lane(const double overlap, const double R_star, const double nx, const double ny, const double nz,
              const double vx, const double vy, const double vz, const double f_n, const double eta_n, double& sx,
              double& sy, double& sz, double& Fx, double& Fy, double& Fz) const noexcept
    {
      const double F_crit = mu_ * std::abs(f_n);
      const double kt     = k_t_ * std::sqrt(R_star * overlap);
      const double eta_t  = x_gt_ * eta_n;
      // Projection onto the tangent plane, magnitude kept (LAMMPS rotate-and-rescale), where the
      // spring has a normal part worth removing.
      const double xi_n   = (sx * nx + sy * ny) + sz * nz;
      const bool   rotate = std::abs(xi_n) * kt > 1e-10 * F_crit;
      const double before = std::sqrt((sx * sx + sy * sy) + sz * sz);
      const double px = sx - xi_n * nx, py = sy - xi_n * ny, pz = sz - xi_n * nz;
      const double after   = std::sqrt((px * px + py * py) + pz * pz);
      const double rescale = before / (after > 0.0 ? after : 1.0);
      const double scale   = after > 0.0 ? rescale : 0.0;
      const double qx = px * scale, qy = py * scale, qz = pz * scale;
      sx = (rotate ? qx : sx) + dt_ * vx;
      sy = (rotate ? qy : sy) + dt_ * vy;
      sz = (rotate ? qz : sz) + dt_ * vz;
      Fx = -kt * sx - eta_t * vx;
      Fy = -kt * sy - eta_t * vy;
      Fz = -kt * sz - eta_t * vz;
      // Coulomb limit: the spring is set to the displacement that gives the capped force (none
      // to set while it is zero: then the force is zero).
      const double Fm     = std::sqrt((Fx * Fx + Fy * Fy) + Fz * Fz);
      const bool   slip   = Fm > F_crit;
      const bool   spring = ((sx * sx + sy * sy) + sz * sz) != 0.0;
      const double ratio  = F_crit / (slip ? Fm : 1.0);
      const double cx = -(ratio * Fx + eta_t * vx) / kt, cy = -(ratio * Fy + eta_t * vy) / kt,
                   cz = -(ratio * Fz + eta_t * vz) / kt;
      const double gx = spring ? Fx * ratio : 0.0, gy = spring ? Fy * ratio : 0.0, gz = spring ? Fz * ratio : 0.0;
      const bool   reset = slip & spring;
      sx = reset ? cx : sx;
      sy = reset ? cy : sy;
      sz = reset ? cz : sz;
      Fx = slip ? gx : Fx;
      Fy = slip ? gy : Fy;
      Fz = slip ? gz : Fz;
    }

    double mu_, dt_, k_t_, x_gt_;
  };
} // namespace pdamp::dem
