#pragma once
/**
 * @file granular_stepper.h
 * @brief DemStepper for one contact law, the law a template parameter so the contact loops hold
 * no virtual call (docs/code-structure.md section 2). It composes the parts of a step, each in
 * its own file: the neighbour lists with the contact tables (neighbour_list.h), the two contact
 * loops (pair_forces.h, wall_forces.h), the ledger's work (contact_work.h) and stored energy
 * (stored_energy.h), the kick tables of the flat step loop (kick_tables.h) and the full-step
 * velocities (full_step_velocities.h); it keeps the time loop. Definitions in
 * granular_stepper_impl.h, instantiated for each law beside its row in contact_law_registry.cc.
 */
#include "dem/contact_chunk.h"
#include "dem/contact_guard.h"
#include "dem/contact_laws.h"
#include "dem/contact_work.h"
#include "dem/full_step_velocities.h"
#include "dem/kick_tables.h"
#include "dem/ledger_guard.h"
#include "dem/neighbour_list.h"
#include "dem/particle_view.h"
#include "dem/stepper.h"

namespace pdamp::dem
{
  struct StepperInspection;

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
     * @throws std::invalid_argument for dt <= 0 or a negative skin fraction
     */
    GranularStepper(Particles particles, const StepperSetup& setup);

    void                       step(const pdamp::CavityMotion& motion_next) override;
    std::unique_ptr<DemStepper> clone() const override { return std::make_unique<GranularStepper>(*this); }
    void                       checkpoint(StateArchive& a) override;
    void                       carry_with_cavity(const pdamp::CavityMotion& motion) override;
    void                       throw_fill(const Eigen::Vector3d& velocity_world) override;
    const Particles&           particles() const override { return velocities_.particles(p_); }
    ParticleView               view() const override { return ParticleView(p_, velocities_); }
    const BoxCavity&           cavity() const override { return cavity_; }
    const pdamp::CavityWrench& wrench() const override { return wrench_; }
    EnergyLedger               ledger() const override;
    void                       check_ledger(double time_s) override;
    double                     time() const override { return time_; }
    double                     dt() const override { return dt_; }
    std::uint64_t              n_steps() const override { return n_steps_; }
    std::uint64_t              n_rebuilds() const override { return lists_.n_rebuilds(); }
    std::size_t                n_touching_pairs() const override { return lists_.pairs().n_touching(); }
    std::size_t                n_touching_walls() const override { return lists_.walls().n_touching(); }
    double                     collision_time(double speed) const override;
    std::uint64_t              n_fast_closings() const override { return guard_.fast_closings; }
    ClosingSpeeds              largest_closing_speeds() const override
    {
      return {guard_.closing_pair, guard_.closing_wall};
    }

  private:
    /** @brief dt^2/8 sum (|F|^2/m + |T|^2/I) at the current step (energy_ledger.h) [J]. */
    double verlet_end_term() const;
    friend struct StepperInspection; // tests: contact tables, forced rebuild, reordering

    static const StepperSetup& validated(const StepperSetup& setup);
    void                       rebuild();
    void                       contact_forces(ContactWork* work);
    std::uint32_t              smallest_sphere() const; // index of the smallest radius (p_ not empty)

    double                 dt_;
    Eigen::Vector3d        gravity_; // [m/s^2], world frame
    Law                    pair_law_, wall_law_;
    Particles              p_;      // velocities at the half step after a step (velocity Verlet)
    BoxCavity              cavity_;
    NeighbourList<History> lists_;
    KickTables             kicks_;
    FullStepVelocities     velocities_;
    pdamp::CavityWrench    wrench_;
    ContactWork            work_;
    ContactChunk           chunk_; // scratch of the contact loops
    ContactGuard           guard_; // overlap and fast-closing checks of the contact loops
    double                 time_ = 0.0, initial_mechanical_ = 0.0;
    double                 initial_end_term_ = 0.0; ///< verlet_end_term() at the start
    DissipationMark        checked_;                ///< the ledger at the last check_ledger()
    std::uint64_t          n_steps_ = 0;
  };
} // namespace pdamp::dem
