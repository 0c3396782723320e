#pragma once
/**
 * @file granular_stepper.h
 * @brief DemStepper for one contact law, the law a template parameter so the pair loops hold
 * no virtual call (docs/code-structure.md section 2). Definitions in granular_stepper_impl.h,
 * instantiated for the laws of contact_laws.h in granular_stepper.cc.
 */
#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/neighbour_grid.h"
#include "dem/stepper.h"

namespace pdamp::dem
{
  /** @brief Cumulative contact work of a run, taken from the particles by each mechanism [J]. */
  struct ContactWork
  {
    double normal_pp     = 0.0; ///< by normal forces of particle-particle contacts
    double tangential_pp = 0.0; ///< by tangential forces of particle-particle contacts
    double normal_pw     = 0.0; ///< by normal forces of particle-wall contacts
    double tangential_pw = 0.0; ///< by tangential forces of particle-wall contacts
    double walls_input   = 0.0; ///< done on the particles by the walls' motion
  };

  /** @brief Velocity-Verlet DEM with contact law Law (e.g. OlsonLaw, HertzMindlinLaw). */
  template <class Law>
  class GranularStepper final : public DemStepper
  {
  public:
    using History = typename Law::History; ///< per-contact state of Law

    /**
     * @brief Build lists and evaluate the initial forces (no history update is counted as work).
     * @param[in] particles initial state (world frame)
     * @param[in] setup     material, cavity, dt, options, initial cavity motion
     */
    GranularStepper(Particles particles, const StepperSetup& setup);

    void                       step(const pdamp::CavityMotion& motion_next) override;
    const Particles&           particles() const override;
    const BoxCavity&           cavity() const override { return cavity_; }
    const pdamp::CavityWrench& wrench() const override { return wrench_; }
    EnergyLedger               ledger() const override;
    void                       rebuild_neighbours() override { rebuild(); }
    void                       reorder(const std::vector<std::uint32_t>& new_to_old) override;
    double                     time() const override { return time_; }
    double                     dt() const override { return dt_; }
    std::uint64_t              n_steps() const override { return n_steps_; }
    std::uint64_t              n_rebuilds() const override { return n_rebuilds_; }
    std::size_t                n_touching_pairs() const override { return pairs_.n_touching(); }
    std::size_t                n_touching_walls() const override { return walls_.n_touching(); }
    double                     collision_time(double speed) const override;

    /** @brief Particle-particle contact table (keys, indices, history). */
    const ContactTable<History>& pair_table() const noexcept { return pairs_; }

    /** @brief Particle-wall contact table. */
    const ContactTable<History>& wall_table() const noexcept { return walls_; }

  private:
    void rebuild();
    void refresh_kick_tables(double kick);
    void full_step_velocity(std::uint32_t i, Eigen::Vector3d& v, Eigen::Vector3d& w) const noexcept;
    void pair_forces(bool count_work);
    void wall_forces(bool count_work);

    double                       dt_;
    double                       skin_;
    StepperOptions               options_;
    Law                          pair_law_, wall_law_;
    Particles                    p_;
    BoxCavity                    cavity_;
    NeighbourGrid                grid_;
    ContactTable<History>        pairs_, walls_, scratch_;
    std::vector<Eigen::Vector3d> p_cavity_, p_ref_; // cavity-frame positions at the last rebuild
    std::vector<std::uint32_t>   busy_rows_;        // rows touching now or at the last step
    // Pair rows by their gap at the last rebuild, in n_gap_bins bins of skin/n_gap_bins: a row whose
    // gap exceeds twice the displacement bound cannot touch yet, so its bin is skipped.
    static constexpr int         n_gap_bins = 4;
    std::vector<std::uint32_t>   rows_by_gap_;
    std::vector<std::uint8_t>    gap_bin_of_row_;
    std::size_t                  gap_bin_end_[n_gap_bins] = {};
    // kick/m_i, kick/I_i and kick g per component (3n, particle-major), for the flat step loop.
    std::vector<double>          kick_per_component_, spin_kick_per_component_, gravity_kick_per_component_;
    double                       kick_of_table_ = 0.0; // the kick they hold; 0 = stale
    pdamp::CavityWrench          wrench_;
    ContactWork                  work_;
    double                       time_ = 0.0, initial_mechanical_ = 0.0, disp_bound_ = 0.0;
    bool                         rotated_ = false; // the cavity rotated since the last rebuild
    bool                         lagging_ = false; // velocities are at the half step (after a step)
    mutable Particles            view_;            // particles() with full-step velocities
    mutable std::uint64_t        view_step_ = ~std::uint64_t{0};
    std::uint64_t                n_steps_ = 0, n_rebuilds_ = 0;
  };

  extern template class GranularStepper<OlsonLaw>;
  extern template class GranularStepper<HertzMindlinLaw>;
} // namespace pdamp::dem
