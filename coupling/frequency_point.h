#pragma once
/**
 * @file frequency_point.h
 * @brief One point of a frequency response (docs/design.md section 5): the structure starts
 * about its static equilibrium under the settled fill's weight, in the linear steady state with
 * the fill as rigid added mass (default), at rest, or from the state the previous point of a
 * continuation sweep left; the drive runs, phase-continuous, until the tip's cycle-wise
 * first-harmonic amplitude is steady by batch means (fem/steady_state.h).
 */
#include "core/scene_defaults.h"
#include "core/state_archive.h"
#include "coupling/coupled_stepper.h"
#include "coupling/point_regime.h"
#include "coupling/point_start.h"
#include "fem/steady_state.h"

#include <functional>
#include <limits>
#include <vector>

namespace pdamp::coupling
{
  /** @brief How a frequency point is run. */
  struct PointSetup
  {
    fem::HarmonicDrive drive;          ///< tip-equivalent amplitude [N] and frequency [Hz]
    /// DEM step (the structure's step when there is no DEM) [s]
    double             dt       = scene_defaults::time_step;
    unsigned int       substeps = 0;   ///< DEM steps per structure step; 0: automatic (coupled_stepper.h)
    PointStart         start    = PointStart::steady;
    /// false (`cavity/rotation = none`): the fill's cavity translates with the structure but
    /// does not turn (CoupledStepper)
    bool               follow_rotation = true;
    fem::SteadyOptions steady;         ///< batches, tolerance, min and max drive time
    std::function<void(double)> on_progress; ///< fraction of time/max done (may be empty)
    /** @brief Called after each structure step with the time since the drive started [s]. */
    std::function<void(double, const fem::Structure&)> on_step;
    /**
     * @brief Called at each drive-cycle end, after the ledgers' check, with a function that
     * saves the point's own state (PointRun::checkpoint): where a checkpoint may be written.
     */
    std::function<void(const std::function<void(StateArchive&)>& save_point)> at_cycle_end;
  };

  /** @brief What a frequency point reports. */
  struct PointResult
  {
    double frequency_hz            = 0.0;
    double tip_amplitude_m         = 0.0; ///< first-harmonic amplitude of one fit over the averaged cycles [m]
    double tip_amplitude_stderr_m  = 0.0; ///< its standard error (fem/steady_state.h) [m]
    double tip_amplitude_cycle_mean_m = 0.0; ///< mean of the averaged cycles' own fit amplitudes [m]
    unsigned int n_batches         = 0;   ///< batches of the estimate [-]
    unsigned int batch_cycles      = 0;   ///< cycles per batch [-]
    double tip_phase_rad           = 0.0; ///< phase of the fit over the cycles used, relative to the drive [rad]
    double tip_amplitude_accel_m   = 0.0; ///< tip acceleration RMS x sqrt 2 / w^2 over those cycles (the paper's test) [m]
    bool   converged               = false;
    double simulated_time_s        = 0.0; ///< drive time, settling excluded [s]
    double averaged_time_s         = 0.0; ///< drive time the estimate rests on [s]
    std::uint64_t steps            = 0;   ///< DEM steps (structure steps without particles) of the drive
    double wall_time_s             = 0.0;
    CoupledEnergies per_cycle;            ///< change over the cycles used, per drive cycle [J]
    CoupledEnergies total;                ///< since the drive started [J]
    unsigned int    substeps = 1;         ///< DEM steps per structure step used [-]
    /// contacts that closed too fast for the step during the drive (DemStepper::n_fast_closings) [-]
    std::uint64_t   fast_closings = 0;
    PointStart      start    = PointStart::steady; ///< how the point began
    PointRegime     regime   = PointRegime::no_fill; ///< what the fill did over the averaged cycles
    PointFill       fill_model = PointFill::none;      ///< how the point carried the fill
    /// the cavity's peak acceleration / g with the fill rigid, from the linear response before
    /// the point ran (`particles/model = auto` decides by it); NaN where not computed [-]
    double rigid_gamma = std::numeric_limits<double>::quiet_NaN();
    double settle_time_s           = 0.0; ///< settling of the bed this point's fill came from [s] (0: no fill)
    double settle_kinetic_energy_j = 0.0; ///< its kinetic energy at the end of settling [J]
  };

  /**
   * @brief One frequency point as an object, so that its state can be saved at a cycle end and
   * restored (checkpoint and restart): construction starts it (setup.start), run() drives and
   * couples until steady, result() reports. A restart builds it the same way on the rebuilt
   * structure and fill, restores their states and then this one's, and calls run().
   */
  class PointRun
  {
  public:
    /** @copydoc run_frequency_point */
    PointRun(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup);

    /** @brief Step until steady (or time/max). */
    void run();

    /** @brief What the point reports (after run()). */
    PointResult result() const;

    /** @brief Save or restore the stepping, the steady-state statistics and the energies at
     * every cycle end; the structure's and the fill's states are their owners' to save. */
    void checkpoint(StateArchive& a);

  private:
    fem::Structure&              structure_;
    dem::DemStepper*             particles_;
    PointSetup                   setup_;
    PointStart                   start_;
    double                       phase_at_start_;
    CoupledStepper               coupled_;
    fem::SteadyStateDetector     detector_;
    std::vector<CoupledEnergies> at_cycle_end_;
    double                       next_report_ = 0.0;
    double                       wall_before_ = 0.0; ///< wall time of the runs before a restart [s]
    double                       wall_s_      = 0.0; ///< wall time of run() [s]
  };

  /**
   * @brief Start (setup.start), drive and couple until steady.
   * @param[in,out] structure at any state; a fresh start restarts it at t = 0
   * @param[in,out] particles a settled DEM fill in the cavity, or nullptr
   * @throws std::invalid_argument for a step the structure cannot take (exit 2 in the CLI);
   *         std::runtime_error when the DEM goes unstable (exit 1)
   */
  PointResult run_frequency_point(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup);
} // namespace pdamp::coupling
