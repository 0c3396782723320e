#pragma once
/**
 * @file neighbour_grid.h
 * @brief Candidate contacts from a uniform cell grid in the cavity frame with a skin
 * (docs/code-structure.md section 4; LAMMPS `neighbor skin bin`). Rows come out sorted by
 * their stable-id keys.
 */
#include "dem/box_cavity.h"

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace pdamp::dem
{
  /** @brief Builds the particle-particle and particle-wall candidate lists; reuses its buffers. */
  class NeighbourGrid
  {
  public:
    /**
     * @brief Bin the particles. Cells are at least 2 max(radius) + skin wide and cover the
     * inside of the cavity; a particle outside it is put in the nearest boundary cell.
     * @param[in] p_cavity positions in the cavity frame [m]
     * @param[in] radius   radii [m]
     * @param[in] id       stable ids, a permutation of 0..n-1
     * @param[in] cavity   the box (half size)
     * @param[in] skin     extra distance kept in the lists [m], >= 0
     */
    void bin(const std::vector<Eigen::Vector3d>& p_cavity, const std::vector<double>& radius,
             const std::vector<std::uint32_t>& id, const BoxCavity& cavity, double skin);

    /**
     * @brief Pairs with centre distance < R_i + R_j + skin, keys ascending (pair_key).
     * @param[out] key    pair keys on stable ids
     * @param[out] first  index of the particle with the smaller id
     * @param[out] second index of the other particle
     */
    void pairs(const std::vector<Eigen::Vector3d>& p_cavity, const std::vector<double>& radius,
               const std::vector<std::uint32_t>& id, std::vector<std::uint64_t>& key,
               std::vector<std::uint32_t>& first, std::vector<std::uint32_t>& second);

    /**
     * @brief Particle-wall candidates with distance to the wall < R + skin, keys ascending.
     * @param[out] key    wall keys (wall_key)
     * @param[out] first  particle index
     * @param[out] second wall id 0..5
     */
    void walls(const std::vector<Eigen::Vector3d>& p_cavity, const std::vector<double>& radius,
               const std::vector<std::uint32_t>& id, const BoxCavity& cavity,
               std::vector<std::uint64_t>& key, std::vector<std::uint32_t>& first,
               std::vector<std::uint32_t>& second) const;

    /**
     * @brief A permutation (new index -> old index) that sorts particles by cell, for
     * Particles::permute; valid after bin().
     */
    std::vector<std::uint32_t> cell_order() const { return cell_particles_; }

  private:
    int cell_of(const Eigen::Vector3d& p, int axis) const noexcept;

    double                     skin_ = 0.0;
    Eigen::Vector3d            lower_ = Eigen::Vector3d::Zero(), inv_cell_ = Eigen::Vector3d::Ones();
    int                        n_[3] = {1, 1, 1};
    std::vector<std::uint32_t> cell_start_, cell_particles_, cell_of_particle_, index_of_id_, local_fill_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> local_; // (id, index) of one particle's neighbours
  };
} // namespace pdamp::dem
