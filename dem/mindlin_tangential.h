#pragma once
/**
 * @file mindlin_tangential.h
 * @brief Mindlin tangential spring with Coulomb limit and tangential damping, as LAMMPS'
 * `tangential mindlin kt xgt mu` (pair_granular.cpp, 29Sep2021), the peers' law.
 */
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
      const double    F_crit = mu_ * std::abs(n.force);
      const double    kt     = k_t_ * std::sqrt(k.R_star * k.overlap);
      const double    eta_t  = x_gt_ * n.damping;
      Eigen::Vector3d& xi    = h.spring;
      // Projection onto the tangent plane, magnitude kept (LAMMPS rotate-and-rescale).
      const double xi_n = xi.dot(k.normal);
      if (std::abs(xi_n) * kt > 1e-10 * F_crit)
      {
        const double before = xi.norm();
        xi -= xi_n * k.normal;
        const double after = xi.norm();
        xi *= after > 0.0 ? before / after : 0.0;
      }
      xi += dt_ * k.v_t;
      Eigen::Vector3d F  = -kt * xi - eta_t * k.v_t;
      const double    Fm = F.norm();
      if (Fm > F_crit)
      {
        if (xi.squaredNorm() != 0.0)
        {
          // Coulomb limit: spring set to the displacement that gives the capped force.
          xi = -(F_crit / Fm * F + eta_t * k.v_t) / kt;
          F *= F_crit / Fm;
        }
        else
          F.setZero();
      }
      return F;
    }

    /** @brief Spring energy 1/2 k_t |xi|^2 at the current contact radius [J]. */
    double stored_energy(double overlap, double R_star, const History& h) const noexcept
    {
      return 0.5 * k_t_ * std::sqrt(R_star * overlap) * h.spring.squaredNorm();
    }

  private:
    double mu_, dt_, k_t_, x_gt_;
  };
} // namespace pdamp::dem
