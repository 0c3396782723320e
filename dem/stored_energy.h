#pragma once
/**
 * @file stored_energy.h
 * @brief Elastic energy held in the closed contacts, for the energy ledger (docs/design.md section 4): what
 * the contacts took from the particles and still hold is not dissipated.
 */
#include "dem/box_cavity.h"
#include "dem/contact_table.h"
#include "dem/particles.h"

#include <cstddef>
#include <cstdint>

namespace pdamp::dem
{
  /** @brief Energy in the closed contacts now [J]. */
  struct StoredEnergy
  {
    double normal        = 0.0; ///< normal springs, particle-particle and particle-wall
    double tangential_pp = 0.0; ///< tangential springs of particle-particle contacts
    double tangential_pw = 0.0; ///< tangential springs of particle-wall contacts
  };

  /**
   * @brief Sum the laws' stored energies over the touching rows, at the overlaps of the current
   * positions (O(rows)).
   * @param[in] pair_law particle-particle law
   * @param[in] wall_law particle-wall law
   * @param[in] pairs    particle-particle rows
   * @param[in] walls    particle-wall rows
   * @param[in] p        particles
   * @param[in] cavity   the box at its current pose
   */
  template <class Law>
  StoredEnergy stored_energy(const Law& pair_law, const Law& wall_law, const ContactTable<typename Law::History>& pairs,
                             const ContactTable<typename Law::History>& walls, const Particles& p,
                             const BoxCavity& cavity)
  {
    StoredEnergy u;
    for (std::size_t r = 0; r < pairs.size(); ++r)
      if (pairs.touching[r])
      {
        const std::uint32_t i = pairs.first[r], j = pairs.second[r];
        const double sum   = pairs.reach[r];
        const double alpha = sum - (p.position_world[i] - p.position_world[j]).norm();
        if (alpha <= 0.0)
          continue;
        const double Rs = p.radius[i] * p.radius[j] / sum;
        u.normal += pair_law.stored_normal(alpha, Rs, pairs.history[r]);
        u.tangential_pp += pair_law.stored_tangential(alpha, Rs, pairs.history[r]);
      }
    for (std::size_t r = 0; r < walls.size(); ++r)
      if (walls.touching[r])
      {
        const std::uint32_t i = walls.first[r];
        const double alpha = p.radius[i] - cavity.distance(cavity.to_cavity(p.position_world[i]), walls.second[r]);
        if (alpha <= 0.0)
          continue;
        u.normal += wall_law.stored_normal(alpha, p.radius[i], walls.history[r]);
        u.tangential_pw += wall_law.stored_tangential(alpha, p.radius[i], walls.history[r]);
      }
    return u;
  }
} // namespace pdamp::dem
