#pragma once
/**
 * @file contact_table.h
 * @brief Contact candidates with their per-contact history (docs/code-structure.md section 3):
 * sorted uint64 keys on stable ids, parallel arrays of current indices, law history and ledger
 * trace. History is carried across neighbour rebuilds by merging old and new sorted keys.
 */
#include "core/state_archive.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /** @brief Key of a particle pair on stable ids, smaller id in the high word. */
  inline std::uint64_t pair_key(std::uint32_t id_a, std::uint32_t id_b) noexcept
  {
    return id_a < id_b ? (std::uint64_t{id_a} << 32) | id_b : (std::uint64_t{id_b} << 32) | id_a;
  }

  /** @brief Key of a particle-wall contact: (particle id, wall id 0..5). */
  inline std::uint64_t wall_key(std::uint32_t id, std::uint32_t wall) noexcept
  {
    return (std::uint64_t{id} << 3) | wall;
  }

  /**
   * @brief What the energy ledger keeps of a contact's previous step, for the trapezoidal work of
   * its force (frame: world). Zero while the contact is open.
   */
  struct ContactTrace
  {
    Eigen::Vector3d force_prev  = Eigen::Vector3d::Zero(); ///< force on i at the previous step [N]
    Eigen::Vector3d normal_prev = Eigen::Vector3d::Zero(); ///< unit normal there [-]
    double          f_n_prev    = 0.0;                     ///< its normal component [N]
    static constexpr bool checkpoint_bitwise = true; ///< copied bit for bit by core/state_archive.h
  };

  /**
   * @brief One table of contact candidates. Row r: key[r] (sorted ascending), first[r] = index of
   * the particle with the smaller id (or the particle, for walls), second[r] = index of the other
   * particle (or the wall id), history[r], trace[r], touching[r] (1 while the contact is closed:
   * kept apart so that the scan over open candidates touches one byte per row).
   */
  template <class History>
  struct ContactTable
  {
    std::vector<std::uint64_t> key;     ///< sorted keys on stable ids
    std::vector<std::uint32_t> first;   ///< current index of particle i
    std::vector<std::uint32_t> second;  ///< current index of particle j, or wall id
    std::vector<History>       history; ///< law state; default-constructed = no contact
    std::vector<ContactTrace>  trace;   ///< ledger state
    std::vector<std::uint8_t>  touching; ///< 1: touching at the last force evaluation
    std::vector<double>        reach;    ///< contact distance: R_i + R_j, or R_i for a wall [m]
    std::vector<double>        r_star;   ///< effective radius R_i R_j/(R_i + R_j), or R_i for a wall (eq. 4) [m]
    std::vector<double>        m_star;   ///< effective mass 1/(1/m_i + 1/m_j), or m_i for a wall [kg]

    /** @brief Number of rows. */
    std::size_t size() const noexcept { return key.size(); }

    /** @brief Save or restore every row (core/state_archive.h). */
    void checkpoint(StateArchive& a) { a(key, first, second, history, trace, touching, reach, r_star, m_star); }

    /** @brief Number of rows whose contact is closed (touching) [-]. */
    std::size_t n_touching() const noexcept
    {
      std::size_t n = 0;
      for (const std::uint8_t t : touching)
        n += t;
      return n;
    }

    /**
     * @brief Take over history and trace from `old` for every key present in both (merge of two
     * sorted key lists, linear time); rows new to this table keep their default state.
     */
    void carry_over_from(const ContactTable& old)
    {
      history.assign(key.size(), History{});
      trace.assign(key.size(), ContactTrace{});
      touching.assign(key.size(), 0);
      std::size_t a = 0;
      for (std::size_t b = 0; b < key.size() && a < old.key.size(); ++b)
      {
        while (a < old.key.size() && old.key[a] < key[b])
          ++a;
        if (a < old.key.size() && old.key[a] == key[b])
        {
          history[b] = old.history[a];
          trace[b]    = old.trace[a];
          touching[b] = old.touching[a];
        }
      }
    }
  };
} // namespace pdamp::dem
