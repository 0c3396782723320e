#pragma once
/**
 * @file damped_structure.h
 * @brief A case's structure with its damper, ready to run frequency points: the structure model
 * of `structure/model` carrying the cavity, and the fill in it as `particles/model` says: the
 * DEM fill, a rigid body at the cavity centre (fem/carried_body.h), or per point the one of the
 * two that `auto` picks (none for an empty cavity). Used by `pdamp run` and `pdamp sweep`.
 *
 * `auto` takes the rigid fill where the largest cavity acceleration the point's start can reach,
 * predicted with the fill rigid (the carried structure's linear response, before any step), is
 * below particles/rigid_below g (coupling/start_reach.h): the steady level from the steady start
 * and after a rigid point (which hands over that steady state); from rest the steady level plus
 * the free response that cancels it (twice the level at resonance); after a simulated fill that
 * rode along and stopped converged, the steady level plus the free response the drive's step
 * from the last frequency starts (the difference of the two frequencies' steady states; after
 * an unconverged one, as from rest). There the fill
 * cannot lift off and rides along, and the DEM answer differs from the rigid one by what
 * docs/rigid-fill measures. A continued point stays DEM after a
 * DEM point that bounced, since a bouncing fill keeps bouncing below 1 g on the way down (the
 * single sphere to 0.53 g, docs/predict), and so does a thrown start (a start on the bouncing
 * branch). A rigid point starts in its linear steady state, its
 * exact answer, whatever the sweep asks; a DEM point after a rigid one in a continuation starts
 * from the state the rigid fill hands over: the same steady state at its own frequency with the
 * settled bed carried on the floor, moving with the cavity (`steady`, coupling/point_start.h).
 *
 * The case is put together here and only here, in this order: the drive's force from the
 * empty-cavity calibration, the structure of each frequency's K, the fill placed at the
 * cavity's rest pose, the fastest impact it can see, the step (chosen or checked once, against
 * the structure's stable step), then the fill's stepper, built once with that step.
 */
#include "coupling/case_parameters.h"
#include "coupling/case_structure.h"
#include "coupling/fill_settling.h"
#include "coupling/frequency_point.h"
#include "coupling/step_choice.h"
#include "coupling/transient_window.h"
#include "core/state_archive.h"
#include "dem/impact_bound.h"
#include "dem/particles.h"
#include "dem/stepper.h"
#include "fem/modal_truncation.h"
#include "fem/structure.h"
#include "fem/structure_factory.h"

#include <complex>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace pdamp::coupling
{
  /** @brief Checkpoints inside a point (`--checkpoint-every`, `--restart`). */
  struct PointCheckpoint
  {
    /// Restart: an archive positioned at this point's part (the caller's own part read first);
    /// the settling is not redone, the state is that of the checkpoint. nullptr: a fresh run.
    StateArchive* restore = nullptr;
    /// At each drive-cycle end: called with a function that appends this structure's and the
    /// point's state to an archive (the caller writes its own part first). May be empty.
    std::function<void(const std::function<void(StateArchive&)>& save)> at_cycle_end;
  };

  /**
   * @brief Structure + fill of one case. The fill settles once (the first point asks for it)
   * and the settled bed is kept: every fresh point starts from a copy of it (same seed, same
   * bed), a continued point from the state the previous point left.
   */
  class DampedStructure
  {
  public:
    /**
     * @param[in] p           the case
     * @param[in] frequencies the drive frequencies it will run at [Hz]: the fastest impact the
     *                        fill can see is bounded from the structure's response there (step_choice.h)
     * @param[in] make_structure the structure model's factory (the program's: apps/setup/structure_builder.h)
     * @param[in] reference   the reference modes of `structure/modes = auto` for a model the
     *                        caller builds (the solid's); empty: the EB beam's. Asked once.
     * @throws UsageError for inconsistent input (a step the structure cannot take or that cannot
     *         resolve the fill's contacts, a bad fill), before any work
     */
    DampedStructure(const CaseParameters& p, const std::vector<double>& frequencies,
                    CaseStructureFactory make_structure, ReferenceModesFactory reference = {});

    /**
     * @brief Run one frequency point.
     * @param[in] frequency drive frequency [Hz]
     * @param[in] start     steady, rest or thrown: structure restarted and the settled fill
     *                      copied (coupling/point_start.h); continued: continue from the state
     *                      reached (sweeps up/down; the first point of a case starts as time/start)
     * @param[in] progress  fraction of time/max done (may be empty)
     * @throws RunFailure when the run goes unstable
     */
    coupling::PointResult run(double frequency, coupling::PointStart start, const std::function<void(double)>& progress = {},
                              const std::function<void(double, const fem::Structure&)>& on_step = {},
                              const PointCheckpoint& checkpoint = {});

    /** @brief How the fill's settling ended (all zero without a simulated fill, or before the
     * first point). */
    const coupling::SettleReport& settling() const { return settling_; }

    /** @brief The drive's tip-equivalent force amplitude for drive/level [N]. */
    double tip_force() const { return force_; }
    /** @brief The DEM step (time/dt or the automatic one) and how it resolves the contacts. */
    const StepChoice& step_choice() const { return step_; }
    /** @brief The slowest free response its points can carry (coupling/transient_window.h). */
    const coupling::TransientScales& transient_scales() const { return transient_; }
    /** @brief The most modes K any point keeps (structure/modes, or chosen by auto, each
     * frequency its own) and, for auto, the largest truncation error predicted (NaN for a fixed K). */
    fem::ModeChoice mode_choice() const;
    /** @brief Each frequency's K, in the order the frequencies were given. */
    std::vector<unsigned int> modes_by_frequency() const;
    /**
     * @brief The cavity's peak acceleration / g at a frequency with the fill carried rigid, from
     * the linear response (what `auto` decides by) [-].
     */
    double rigid_gamma(double frequency);

    /** @brief The case's structure model. */
    fem::StructureModel model() const { return p_.structure.model; }
    /**
     * @brief Save or restore the state between points (the settled bed, the fill, the structure,
     * the settling's report): a sweep's continuation branch resumes from it.
     */
    void checkpoint(StateArchive& a);

    /** @brief True when particles are simulated. */
    bool has_particles() const { return dem_ != nullptr; }
    /** @brief The structure of the last point run, or of the last frequency given before any
     * (for its time series and its rest pose, which every K shares). */
    const fem::Structure& structure() const { return *structure_; }
    /** @brief The fill's stepper (its particles() copies the arrays: ask only when needed),
     * nullptr without a simulated fill or while the point runs (or last ran) the fill rigid. */
    const dem::DemStepper* fill() const
    {
      return point_fill_ == coupling::PointFill::rigid ? nullptr : dem_.get();
    }

  private:
    /// The start a point asked for as `start` takes: a continuation before any point has run
    /// starts as time/start says.
    coupling::PointStart effective_start(coupling::PointStart start) const;
    /// How a point started as `start` carries the fill, `reach` the largest cavity acceleration
    /// / g its start can reach with the fill riding along (the file comment's rule).
    coupling::PointFill fill_model_at(double reach, coupling::PointStart start) const;
    /// The cavity's acceleration phasor / g at a frequency with the fill carried rigid, from the
    /// linear response [-].
    std::complex<double> rigid_acceleration(double frequency);
    /// The largest cavity acceleration / g a point at `frequency` started as `start` can reach
    /// with the fill riding along, `a` its rigid_acceleration (coupling/start_reach.h).
    double start_reach(double frequency, std::complex<double> a, coupling::PointStart start);
    /// The point's setup for the model it carries the fill by.
    coupling::PointSetup point_setup(double frequency, coupling::PointStart start, coupling::PointFill model,
                                     const std::function<void(double)>& progress,
                                     const std::function<void(double, const fem::Structure&)>& on_step,
                                     const PointCheckpoint& checkpoint);
    /// Continue a point from a checkpoint inside it.
    coupling::PointResult resume(double frequency, const coupling::PointSetup& setup, StateArchive& restore);
    /// Run a built point to its end and report, with the fill's and settling's figures.
    coupling::PointResult finish(coupling::PointRun& point, double frequency, coupling::PointFill model, double gamma);
    /// The cavity's fastest motion at each frequency, for the impact bound (sets cavity_speed_).
    std::vector<dem::CavityShaking> cavity_motions(const std::vector<double>& frequencies);
    /// The structure of frequency f, empty or carrying the fill rigid, built on first use.
    fem::Structure& built(double frequency, bool carries);
    /// The structure with K modes, empty or carrying, built on first use.
    fem::Structure& built_with(unsigned int modes, bool carries);
    /// built(), made the current one.
    fem::Structure& select(double frequency, bool carries = false);

    /// A structure of the case with its K (structure/modes as resolved), empty or carrying.
    struct Built
    {
      unsigned int                    modes;
      bool                            carries; ///< the fill as a rigid body (fem/carried_body.h)
      std::unique_ptr<fem::Structure> structure;
    };

    CaseParameters                   p_;
    CaseStructureFactory             make_structure_;
    ReferenceModesFactory            reference_; ///< the caller's, answered once (the solid's solve is seconds)
    double                           force_ = 0.0;
    double                           cavity_speed_ = 0.0; ///< fastest wall point over the run [m/s]
    StepChoice                       step_;
    coupling::TransientScales        transient_;
    bool                             rigid_points_ = false; ///< particles/model rigid or auto, with a fill
    StepChoice                       rigid_step_;           ///< a rigid point's step (no contacts)
    coupling::TransientScales        rigid_transient_;      ///< and its free response
    coupling::PointFill              last_fill_   = coupling::PointFill::none; ///< of the last point run
    coupling::PointRegime            last_regime_ = coupling::PointRegime::no_fill;
    double                           last_frequency_ = 0.0;   ///< [Hz]
    bool                             last_converged_ = false; ///< it stopped on the steady-state rule
    coupling::PointFill              point_fill_  = coupling::PointFill::none; ///< of the point running
    double                           point_gamma_ = 0.0; ///< its rigid_gamma
    CavityMotion                     rest_;              ///< the cavity at rest, where the fill settles
    fem::StructureInputs             inputs_; ///< the case's structure, K unresolved
    fem::FillLoad                    fill_;   ///< the simulated fill's load, for the mode rule
    bool                             shared_modes_ = false; ///< a continued sweep: one K for all points
    unsigned int                     shared_       = 0;     ///< that K
    std::vector<std::pair<double, fem::ModeChoice>> modes_; ///< each frequency's K, in the order met
    std::vector<Built>               structures_;           ///< one per K used
    fem::Structure*                  structure_ = nullptr;  ///< the current one, in structures_
    std::unique_ptr<dem::DemStepper> dem_;
    std::unique_ptr<dem::DemStepper> settled_; ///< the settled bed every fresh point copies
    coupling::SettleReport           settling_;
    bool                             used_ = false; ///< a point has run on structure_ / dem_
    std::uint64_t                    fast_before_ = 0; ///< the fill's fast closings when the point began
  };
} // namespace pdamp::coupling
