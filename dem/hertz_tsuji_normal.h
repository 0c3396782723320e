#pragma once
/**
 * @file hertz_tsuji_normal.h
 * @brief Hertz normal force with Tsuji damping from a restitution coefficient, as LAMMPS'
 * `pair granular hertz kn e ... damping tsuji` (the peers' law; bench/in.lammps).
 */
#include "dem/contact_chunk.h"
#include "dem/contact_kinematics.h"
#include "dem/parameters.h"

#include <cmath>

namespace pdamp::dem
{
  /** @brief Stateless normal law: the history is empty. */
  struct HertzTsujiHistory
  {
  };

  /**
   * @brief Tsuji damping prefactor alpha(e), the polynomial LAMMPS uses for `damping tsuji`
   * (pair_granular.cpp; Tsuji et al. 1992 fit); alpha(0.8) = 0.1127042 [-].
   */
  inline double tsuji_alpha(double e)
  {
    const double e2 = e * e, e3 = e2 * e;
    return 1.2728 - 4.2783 * e + 11.087 * e2 - 22.348 * e3 + 27.467 * e2 * e2 -
           18.022 * e2 * e3 + 4.8218 * e3 * e3;
  }

  /**
   * @brief The damping prefactor whose impacts rebound at e exactly [-]. In units of the
   * approach speed and the Hertz time, every impact of this law is x'' = -x^(3/2) - alpha
   * x^(1/4) x', x(0) = 0, x'(0) = 1, ending where x returns to 0 (no tensile clamp), so its
   * restitution -x'(end) depends on alpha alone, whatever the speed, size or stiffness: alpha
   * is found by bisection on that integral (RK4; tests/dem/restitution_damping_test.cc).
   * @param[in] e restitution in (0, 1]
   */
  double restitution_alpha(double e);

  /** @brief The restitution of an impact of this law with damping prefactor alpha [-]. */
  double restitution_of_alpha(double alpha);

  /**
   * @brief F_N = k_n a alpha - eta_n v_n with k_n = 4/3 E*, a = sqrt(R* alpha), eta_n = alpha(e)
   * sqrt(m* k_n a), alpha(e) by material/damping: Tsuji's fit or restitution_alpha(). No
   * tensile clamp (LAMMPS without `limit_damping`, as the peers' decks).
   */
  class HertzTsujiNormal
  {
  public:
    using History = HertzTsujiHistory;

    /**
     * @param[in] m    material (youngs_modulus, poisson, restitution, wall_stiffness)
     * @param[in] kind particle-particle or particle-wall
     */
    HertzTsujiNormal(const MaterialParameters& m, ContactKind kind, double /*dt*/)
      : E_star_(m.youngs_modulus * effective_moduli(m, kind).E_scale),
        k_n_(4.0 / 3.0 * E_star_),
        alpha_(m.damping == NormalDamping::tsuji ? tsuji_alpha(m.restitution) : restitution_alpha(m.restitution))
    {}

    /** @brief Normal force and eta_n of this contact (history unused). */
    NormalForce force(const PairKinematics& k, History&) const noexcept
    {
      NormalForce n;
      lane(k.overlap, k.R_star, k.m_star, k.v_n, n.force, n.damping);
      return n;
    }

    /** @brief Lane k of a chunk: c.f_n and c.eta_n from its kinematics (dem/contact_kernels.h). */
    void lane(ContactChunk& c, const std::size_t k) const noexcept
    {
      lane(c.overlap[k], c.R_star[k], c.m_star[k], c.v_n[k], c.f_n[k], c.eta_n[k]);
    }

    /** @brief No state to move between a history and a chunk. */
    static void load_state(const History&, ContactChunk&, std::size_t) noexcept {}
    static void store_state(History&, const ContactChunk&, std::size_t) noexcept {} ///< @copydoc load_state

    /** @brief Hertz elastic energy 8/15 E* sqrt(R*) alpha^(5/2) [J]. */
    double stored_energy(double overlap, double R_star, const History&) const noexcept
    {
      return 8.0 / 15.0 * E_star_ * std::sqrt(R_star) * overlap * overlap * std::sqrt(overlap);
    }

    /** @brief Effective modulus E* [Pa]. */
    double instantaneous_modulus() const noexcept { return E_star_; }

  private:
    /// The law for one contact, written once for the per-contact and the chunk paths.
    void lane(const double overlap, const double R_star, const double m_star, const double v_n, double& force,
              double& damping) const noexcept
    {
      const double kn_a = k_n_ * std::sqrt(R_star * overlap);
      const double eta  = alpha_ * std::sqrt(m_star * kn_a); // damping tsuji
      force             = kn_a * overlap - eta * v_n;
      damping           = eta;
    }

    double E_star_, k_n_, alpha_;
  };
} // namespace pdamp::dem
