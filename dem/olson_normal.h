#pragma once
/**
 * @file olson_normal.h
 * @brief Lee-Radok viscoelastic Hertz normal force of Olson (2003), eqs. 6-12, with the tensile
 * clamp of section 2. With E1 = 0 it is incremental elastic Hertz.
 */
#include "dem/contact_chunk.h"
#include "dem/contact_kinematics.h"
#include "dem/parameters.h"

#include <algorithm>
#include <cmath>

namespace pdamp::dem
{
  /** @brief Per-contact state of OlsonViscoelasticNormal; zero when the contact opens. */
  struct OlsonNormalHistory
  {
    double F0         = 0.0; ///< long-time branch F_0^N (eq. 11) [N]
    double F1         = 0.0; ///< relaxing branch F_1^N (eq. 12) [N]
    double alpha_prev = 0.0; ///< overlap at the previous step [m]
  };

  /**
   * @brief Olson's normal law. Relaxation Psi(t) = E0 + E1 exp(-t/tau1) (eq. 6); the two branch
   * forces advance with the midpoint rule (eqs. 11-12): relaxation factors exp(-dt/tau1) and
   * exp(-dt/(2 tau1)) of eq. 12, and the load increment alpha^(1/2) alpha-dot dt at t+dt/2 over
   * the step's overlap change (velocity-Verlet moves the centres with the half-step velocity).
   * `material/olson_increment` chooses how that increment is evaluated:
   * - `midpoint` (default, the paper's eqs. 11-12 as printed): alpha(t+dt/2) = the mean of the
   *   overlaps at t and t+dt, so the increment is R^(1/2) alpha_mid^(1/2) (alpha - alpha_prev);
   * - `exact`: the integral of R^(1/2) alpha^(1/2) d(alpha) over the step,
   *   2/3 R^(1/2) (alpha^(3/2) - alpha_prev^(3/2)). The two agree to second order in a smooth
   *   contact, but alpha^(1/2) is singular at contact onset: with `midpoint` the E1 = 0 peak
   *   force converges to Hertz only about as dt (measured, tests/dem/olson_test.cc), with
   *   `exact` the law is Hertz at every step and the impact converges as dt^2.
   * F_N = max(0, F0 + F1) (tensile clamp); F0, F1 keep evolving while the clamp is active.
   */
  class OlsonViscoelasticNormal
  {
  public:
    using History = OlsonNormalHistory;

    /**
     * @param[in] m    material (E0, E1, tau1, poisson)
     * @param[in] kind particle-particle or particle-wall (sets E* / E)
     * @param[in] dt   time step [s], > 0
     */
    OlsonViscoelasticNormal(const MaterialParameters& m, ContactKind kind, double dt)
    {
      const double scale = effective_moduli(m, kind).E_scale;
      // eqs. 11-12 for identical spheres carry R^(1/2) E_i/(1-nu^2) = 2 E_i* sqrt(R*); the same
      // 2 E_i* sqrt(R*) holds for a wall with its own E_i* (docs/design.md section 2).
      two_E0_star_ = 2.0 * m.E0 * scale;
      two_E1_star_ = 2.0 * m.E1 * scale;
      decay_       = std::exp(-dt / m.tau1);
      half_decay_  = std::exp(-0.5 * dt / m.tau1);
      E0_star_     = m.E0 * scale;
      E_inst_star_ = (m.E0 + m.E1) * scale;
      exact_       = m.olson_increment == OlsonIncrement::exact;
    }

    /**
     * @brief Advance the branch forces to this step and return F_N (eqs. 10-12, clamp).
     * @param[in] k kinematics (overlap > 0)
     * @param[in,out] h contact state
     */
    NormalForce force(const PairKinematics& k, History& h) const noexcept
    {
      double F = 0.0;
      if (exact_)
        lane<true>(k.overlap, k.R_star, h.F0, h.F1, h.alpha_prev, F);
      else
        lane<false>(k.overlap, k.R_star, h.F0, h.F1, h.alpha_prev, F);
      return {F, 0.0};
    }

    /**
     * @brief Lane k of a chunk: c.f_n (c.eta_n = 0) from its kinematics; F0, F1, alpha_prev in
     * slots 0-2. Exact: material/olson_increment = exact (the kernels pick it once per chunk).
     */
    template <bool Exact>
    void lane(ContactChunk& c, const std::size_t k) const noexcept
    {
      lane<Exact>(c.overlap[k], c.R_star[k], c.state[0][k], c.state[1][k], c.state[2][k], c.f_n[k]);
      c.eta_n[k] = 0.0;
    }

    /** @brief Whether the increment is `exact` (else `midpoint`). */
    bool exact_increment() const noexcept { return exact_; }

    /** @brief F0, F1, alpha_prev into slots 0-2 of lane k. */
    static void load_state(const History& h, ContactChunk& c, const std::size_t k) noexcept
    {
      c.state[0][k] = h.F0;
      c.state[1][k] = h.F1;
      c.state[2][k] = h.alpha_prev;
    }

    /** @brief F0, F1, alpha_prev back from slots 0-2 of lane k. */
    static void store_state(History& h, const ContactChunk& c, const std::size_t k) noexcept
    {
      h.F0         = c.state[0][k];
      h.F1         = c.state[1][k];
      h.alpha_prev = c.state[2][k];
    }

    /**
     * @brief Elastic energy held by the contact [J]: the long-time branch's Hertz energy
     * 8/15 E0* sqrt(R*) alpha^(5/2) plus what the relaxing branch's spring holds, the work it
     * would give back if unloaded faster than it relaxes. Unloaded so, the branch is Hertzian
     * with E1*: F1(a) = c (a^(3/2) - a_z^(3/2)), c = 4/3 E1* sqrt(R*), vanishing at a_z with
     * a_z^(3/2) = alpha^(3/2) - F1 / c, so it holds
     * c [2/5 (alpha^(5/2) - a_z^(5/2)) - a_z^(3/2) (alpha - a_z)] (also for F1 < 0, a_z > alpha).
     * With tau1 -> infinity that is 8/15 E1* sqrt(R*) alpha^(5/2), and the law is elastic with
     * E0 + E1: the ledger then shows no dissipation inside a contact. Counting the E0 branch
     * alone booked the relaxing branch's energy as dissipated until the contact opened (15 % of
     * the impact energy at peak compression).
     */
    double stored_energy(double overlap, double R_star, const History& h) const noexcept
    {
      const double root_R = std::sqrt(R_star);
      const double a32    = overlap * std::sqrt(overlap);
      double       u      = 8.0 / 15.0 * E0_star_ * root_R * overlap * a32;
      if (two_E1_star_ > 0.0)
      {
        const double c   = 2.0 / 3.0 * two_E1_star_ * root_R; // 4/3 E1* sqrt(R*)
        const double z32 = std::max(0.0, a32 - h.F1 / c);       // F1 above the elastic value: rounding
        const double z   = std::cbrt(z32 * z32);
        u += c * (0.4 * (overlap * a32 - z * z32) - z32 * (overlap - z));
      }
      return u;
    }

    /** @brief Instantaneous effective modulus (E0 + E1)* [Pa]: the stiffest, for the time step. */
    double instantaneous_modulus() const noexcept { return E_inst_star_; }

  private:
    /// Eqs. 11-12 and the clamp for one contact, written once for the per-contact and the chunk
    /// paths.
    template <bool Exact>
    void lane(const double overlap, const double R_star, double& F0, double& F1, double& alpha_prev,
              double& force) const noexcept
    {
      // R^(1/2) alpha^(1/2) alpha-dot dt at t+dt/2 of eqs. 11-12 (see the class comment).
      const double root_R    = std::sqrt(R_star);
      const double increment =
        Exact ? 2.0 / 3.0 * root_R * (overlap * std::sqrt(overlap) - alpha_prev * std::sqrt(alpha_prev))
              : root_R * std::sqrt(0.5 * (overlap + alpha_prev)) * (overlap - alpha_prev);
      F0 += two_E0_star_ * increment;                          // eq. 11
      F1         = F1 * decay_ + two_E1_star_ * half_decay_ * increment; // eq. 12
      alpha_prev = overlap;
      force      = std::max(0.0, F0 + F1); // tensile clamp (section 2)
    }

    double two_E0_star_, two_E1_star_, decay_, half_decay_, E0_star_, E_inst_star_;
    bool   exact_;
  };

  /**
   * @brief Loss factor of the standard linear solid Psi(t) of eq. 6 at angular frequency omega:
   * E'' / E' with E(omega) = E0 + E1 i omega tau1 / (1 + i omega tau1) [-].
   */
  inline double olson_loss_factor(const MaterialParameters& m, double omega)
  {
    const double wt = omega * m.tau1, d = 1.0 + wt * wt;
    return (m.E1 * wt / d) / (m.E0 + m.E1 * wt * wt / d);
  }

  /** @brief Maximum loss factor E1 / (2 sqrt(E0 (E0 + E1))) (docs/design.md section 2) [-]. */
  inline double olson_max_loss_factor(const MaterialParameters& m)
  {
    return m.E1 / (2.0 * std::sqrt(m.E0 * (m.E0 + m.E1)));
  }
} // namespace pdamp::dem
