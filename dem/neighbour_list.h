#pragma once
/**
 * @file neighbour_list.h
 * @brief The contact candidates of a stepper and when to renew them (docs/code-structure.md
 * sections 3 and 4; LAMMPS `neighbor skin bin` with `neigh_modify check yes`).
 *
 * The lists hold every contact while no particle has moved more than skin/2 relative to the
 * cavity since the last rebuild. A rebuild bins the particles in the cavity frame (optionally
 * reordering them by cell for locality), takes the new candidate rows and merges the contact
 * tables' history and ledger trace over from the old rows by key.
 */
#include "dem/box_cavity.h"
#include "dem/contact_table.h"
#include "dem/gap_bins.h"
#include "dem/neighbour_grid.h"
#include "dem/particles.h"
#include "core/cavity_boundary.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pdamp::dem
{
  /** @brief Candidate rows with their contact state (History: the law's), renewed when stale. */
  template <class History>
  class NeighbourList
  {
  public:
    /**
     * @param[in] skin    extra distance kept in the lists [m], >= 0
     * @param[in] reorder sort the particles by cell at each rebuild
     */
    NeighbourList(double skin, bool reorder) : skin_(skin), reorder_(reorder) {}

    /**
     * @brief Renew the rows for the particles and cavity as they are now; history carried over
     * by key. With `reorder` the particles are permuted first (by cell).
     * @param[in,out] p      particles (world frame)
     * @param[in]     cavity the box at its current pose
     * @param[in]     time   simulated time, for the message of a lost sphere [s]
     * @throws std::runtime_error if a centre lies more than its radius beyond a wall
     */
    void rebuild(Particles& p, const BoxCavity& cavity, double time);

    /**
     * @brief At the start of a step: the cavity's state at the new time level (once it has
     * rotated, its axes are taken as not the world's until a rebuild at the world's axes).
     */
    void cavity_moved(const pdamp::CavityMotion& motion) noexcept
    {
      rotated_ = rotated_ || motion.rotation_world != Eigen::Matrix3d::Identity();
    }

    /**
     * @brief After the drift of a step: whether the rows may miss a contact (then rebuild()).
     * While the cavity only translates, the sum of the largest per-step displacements bounds
     * every particle's; once it rotated, the positions are compared with those at the rebuild.
     * @param[in] motion   the cavity's state at the new time level (given to cavity_moved())
     * @param[in] max_step_displacement2 largest squared displacement of a particle relative to the
     *            cavity over this step [m^2]
     * @param[in] p        particles at the new time level
     */
    bool must_rebuild(const pdamp::CavityMotion& motion, double max_step_displacement2, const Particles& p)
    {
      if (!rotated_)
      {
        displacement_bound_ += std::sqrt(max_step_displacement2);
        return 2.0 * displacement_bound_ > skin_;
      }
      const Eigen::Matrix3d        Qt = motion.rotation_world.transpose();
      const Eigen::Vector3d* const X  = p.position_world.data();
      double                       d2 = 0.0;
      for (std::uint32_t i = 0; i < p.size(); ++i)
        d2 = std::max(d2, (Qt * (X[i] - motion.position_world) - x_ref_cavity_[i]).squaredNorm());
      return 4.0 * d2 > skin_ * skin_;
    }

    /** @brief Particle-particle rows (keys, indices, history, trace). */
    ContactTable<History>&       pairs() noexcept { return pairs_; }
    const ContactTable<History>& pairs() const noexcept { return pairs_; } ///< @copydoc pairs()

    /** @brief Particle-wall rows. */
    ContactTable<History>&       walls() noexcept { return walls_; }
    const ContactTable<History>& walls() const noexcept { return walls_; } ///< @copydoc walls()

    /** @brief Pair rows in the order to scan them (by gap bin, GapBins). */
    const std::uint32_t* pair_scan_order() const noexcept { return gap_bins_.order(); }

    /**
     * @brief How many rows of pair_scan_order() may touch now: the bins whose gaps the
     * displacement bound may have closed; all rows once the cavity rotated (no bound is kept).
     */
    std::size_t n_pair_rows_to_scan() const noexcept
    {
      return rotated_ ? pairs_.size() : gap_bins_.n_rows_within(displacement_bound_, skin_);
    }

    /** @brief Scratch of the wall rows for the wall loop's rows in contact (the pair loop scans
     *  its rows directly). */
    std::uint32_t* busy_rows() noexcept { return busy_rows_.data(); }

    /** @brief Whether the cavity's axes may differ from the world's: it was tilted at the
     *  rebuild or has rotated since. */
    bool rotated() const noexcept { return rotated_; }

    /** @brief Rebuilds so far [-]. */
    std::uint64_t n_rebuilds() const noexcept { return n_rebuilds_; }

    /**
     * @brief Save or restore the rows, their histories and the rebuild state, so that a
     * restarted run scans the same rows in the same order (core/state_archive.h). The grid is
     * filled anew at each rebuild and the scratch table overwritten: neither is state.
     */
    void checkpoint(StateArchive& a)
    {
      a.expect_equal(skin_, "neighbour skin");
      a(pairs_, walls_, x_ref_cavity_, busy_rows_, gap_bins_, displacement_bound_, rotated_, n_rebuilds_);
    }

  private:
    double                       skin_;
    bool                         reorder_;
    NeighbourGrid                grid_;
    ContactTable<History>        pairs_, walls_, scratch_;
    std::vector<Eigen::Vector3d> x_ref_cavity_; // cavity-frame centres at the last rebuild [m]
    std::vector<std::uint32_t>   busy_rows_;
    GapBins                      gap_bins_;
    double                       displacement_bound_ = 0.0; // [m], while !rotated_
    bool                         rotated_            = false;
    std::uint64_t                n_rebuilds_         = 0;
  };

  template <class History>
  void NeighbourList<History>::rebuild(Particles& p, const BoxCavity& cavity, const double time)
  {
    const Eigen::Matrix3d Qt = cavity.motion().rotation_world.transpose();
    const Eigen::Vector3d c  = cavity.motion().position_world;
    std::vector<Eigen::Vector3d>& x = x_ref_cavity_;
    x.resize(p.size());
    for (std::uint32_t i = 0; i < p.size(); ++i)
      x[i] = Qt * (p.position_world[i] - c);
    // A centre more than its radius beyond a wall has crossed it: only a blow-up (or a start
    // outside the cavity) does that, and the grid must never bin such a particle.
    const Eigen::Vector3d half = cavity.half_size();
    for (std::uint32_t i = 0; i < p.size(); ++i)
      if (!((x[i].cwiseAbs() - half).maxCoeff() <= p.radius[i]))
        throw std::runtime_error("sphere " + std::to_string(p.id[i]) + " left the cavity at t = " +
                                 std::to_string(time) + " s: the run went unstable (reduce time/dt)");
    if (reorder_ && p.size() > 1)
    {
      grid_.bin(x, p.radius, p.id, cavity, skin_);
      const std::vector<std::uint32_t> order = grid_.cell_order();
      p.permute(order);
      std::vector<Eigen::Vector3d> permuted(x.size());
      for (std::size_t k = 0; k < x.size(); ++k)
        permuted[k] = x[order[k]];
      x.swap(permuted);
    }
    grid_.bin(x, p.radius, p.id, cavity, skin_);
    // New candidate rows, then history and ledger trace merged over from the old rows by key.
    grid_.pairs(x, p.radius, p.id, scratch_.key, scratch_.first, scratch_.second);
    scratch_.carry_over_from(pairs_);
    std::swap(pairs_, scratch_);
    // What each row's contact needs of its two spheres, once per rebuild rather than per step.
    pairs_.reach.resize(pairs_.size());
    pairs_.r_star.resize(pairs_.size());
    pairs_.m_star.resize(pairs_.size());
    for (std::size_t r = 0; r < pairs_.size(); ++r)
    {
      const std::uint32_t i = pairs_.first[r], j = pairs_.second[r];
      pairs_.reach[r]       = p.radius[i] + p.radius[j];
      pairs_.r_star[r]      = p.radius[i] * p.radius[j] / pairs_.reach[r];
      pairs_.m_star[r]      = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
    }
    grid_.walls(x, p.radius, p.id, cavity, scratch_.key, scratch_.first, scratch_.second);
    scratch_.carry_over_from(walls_);
    std::swap(walls_, scratch_);
    walls_.reach.resize(walls_.size());
    walls_.r_star.resize(walls_.size());
    walls_.m_star.resize(walls_.size());
    for (std::size_t r = 0; r < walls_.size(); ++r)
    {
      const std::uint32_t i = walls_.first[r];
      walls_.reach[r]       = p.radius[i];
      walls_.r_star[r]      = p.radius[i]; // flat wall: R* = R_i (docs/design.md section 2)
      walls_.m_star[r]      = 1.0 / p.inv_mass[i];
    }
    busy_rows_.resize(walls_.size());
    gap_bins_.sort(p.position_world, pairs_.first, pairs_.second, pairs_.reach, skin_);
    displacement_bound_ = 0.0;
    // A rebuild in a tilted cavity leaves its axes tilted: the wall pass and the rebuild check
    // must not take them for the world's until the cavity is back at the world's axes.
    rotated_ = cavity.motion().rotation_world != Eigen::Matrix3d::Identity();
    ++n_rebuilds_;
  }
} // namespace pdamp::dem
