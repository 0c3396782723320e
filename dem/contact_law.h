#pragma once
/**
 * @file contact_law.h
 * @brief A contact law as a value type composed of a normal and a tangential part
 * (docs/code-structure.md section 2), with the composed per-contact history.
 */
#include "dem/contact_chunk.h"
#include "dem/contact_kernels.h"
#include "dem/contact_kinematics.h"
#include "dem/parameters.h"

#include <cmath>

namespace pdamp::dem
{
  /**
   * @brief ContactLaw<Normal, Tangential>: the normal part gives F_N (and eta_n), the tangential
   * part uses it. Both derive their constants from MaterialParameters in the constructor and hold
   * no per-contact state.
   */
  template <class Normal, class Tangential>
  class ContactLaw
  {
  public:
    /** @brief Per-contact state: the two parts' histories side by side. */
    struct History
    {
      typename Normal::History     normal;     ///< state of the normal part
      typename Tangential::History tangential; ///< state of the tangential part
      static constexpr bool checkpoint_bitwise = true; ///< copied bit for bit by core/state_archive.h
    };

    /**
     * @param[in] m    material
     * @param[in] kind particle-particle or particle-wall
     * @param[in] dt   time step [s]
     */
    ContactLaw(const MaterialParameters& m, ContactKind kind, double dt)
      : normal_(m, kind, dt), tangential_(m, kind, dt)
    {}

    /** @brief Force on particle i of a touching contact; updates the history. */
    ContactForce force(const PairKinematics& k, History& h) const noexcept
    {
      const NormalForce n = normal_.force(k, h.normal);
      return {n.force, tangential_.force(k, n, h.tangential)};
    }

    /**
     * @brief The law over lanes 0..n-1 of a chunk (its kinematics and state in, f_n and f_t out,
     * state updated): the same arithmetic as force(), vectorised (dem/contact_kernels.h).
     */
    void force_chunk(ContactChunk& c, const std::size_t n) const noexcept { chunk_forces(normal_, tangential_, c, n); }

    /** @brief A contact's history into lane k of a chunk. */
    static void load_state(const History& h, ContactChunk& c, const std::size_t k) noexcept
    {
      Normal::load_state(h.normal, c, k);
      Tangential::load_state(h.tangential, c, k);
    }

    /** @brief Lane k's updated state back into a contact's history. */
    static void store_state(History& h, const ContactChunk& c, const std::size_t k) noexcept
    {
      Normal::store_state(h.normal, c, k);
      Tangential::store_state(h.tangential, c, k);
    }

    /** @brief Elastic energy of the normal part [J]. */
    double stored_normal(double overlap, double R_star, const History& h) const noexcept
    {
      return normal_.stored_energy(overlap, R_star, h.normal);
    }

    /** @brief Elastic energy of the tangential part [J]. */
    double stored_tangential(double overlap, double R_star, const History& h) const noexcept
    {
      return tangential_.stored_energy(overlap, R_star, h.tangential);
    }

    /**
     * @brief Elastic Hertz collision time at the law's stiffest modulus for an impact at
     * `speed` (use it to check dt: about 20 steps per collision or more) [s].
     */
    double collision_time(double R_star, double m_star, double speed) const
    {
      return hertz_contact_time(normal_.instantaneous_modulus(), R_star, m_star, speed);
    }

  private:
    Normal     normal_;
    Tangential tangential_;
  };
} // namespace pdamp::dem
