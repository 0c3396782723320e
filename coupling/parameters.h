#pragma once
/**
 * @file parameters.h
 * @brief Plain parameter structs of the coupled runs (sections `drive`, `time`, `steady`, `sweep`;
 * names as in docs/design.md section 6). Defaults: the paper's scene (docs/design.md sections 1
 * and 5).
 */
#include "core/scene_defaults.h"
#include "coupling/point_start.h"
#include "coupling/sweep_mode.h"

#include <string>
#include <vector>

namespace pdamp::coupling
{
  /** @brief Section `drive`: the harmonic force of constant amplitude. */
  struct DriveParameters
  {
    double      frequency = 38.0;    ///< drive frequency [Hz]
    std::string level     = "200mV"; ///< `200mV`, `400mV` (calibrated, docs/design.md section 1) or `force`
    double      force     = 0.0;     ///< force amplitude when level = force [N]
    double      location  = 0.0254;  ///< stinger position from the root, continuum models [m]

    void validate() const;
  };

  /** @brief Section `time`: the fixed step and the run length limits. */
  struct TimeParameters
  {
    double dt     = scene_defaults::time_step; ///< time step [s] (paper: 0.5 us); unused when dt_auto
    /// `time/dt = auto`: the largest step whose predicted error of the run's answer is within
    /// `accuracy` (coupling/answer_error.h) and that resolves the fastest contact with a margin,
    /// chosen by the command from its scene (coupling/step_choice.h)
    bool   dt_auto = false;
    /// the requested relative error from the step of what the run reports (a point's tip
    /// amplitude, a shaken cavity's power, an impact's energy lost), for `time/dt = auto` and the
    /// coarse-step warning [-]. 1 %: well inside the 2 % standard error the damped points of the
    /// validation set are run to, so that the step is a minor line of a curve's error budget
    /// (docs/olson2003/README.md)
    double accuracy = 0.01;
    double settle = 0.05;   ///< least settling of the fill with the structure at rest [s]
    /// most settling time [s]; a fill not at rest by then is reported with a warning
    double settle_max = 2.0;
    /// the fill is at rest below this fraction of m g d (fill mass, gravity, largest diameter) [-]
    double settle_kinetic = 1e-6;
    /// how a fresh point starts: `steady` (linear steady state, fill as rigid added mass) or `rest`
    PointStart start = PointStart::steady;
    /// least simulated drive time of a frequency point [s]. 10 s is five decay times
    /// 1/(zeta omega_1) of the empty beam's start transient from rest (e^-5 < 1 %); from the
    /// steady start (the default) a structure-only point has no transient and stops at the first
    /// check after it, and 10 s cost ~0.05 s of wall time.
    double min    = 10.0;
    double max    = 15.0;   ///< most simulated drive time of a frequency point [s] (paper: 15 s)
    /// DEM steps per structure step (multi-rate, the wall force averaged over them); 0:
    /// automatic, 1 with particles (energy-exact; n > 1 lags each impulse by up to n dt / 2:
    /// measured errors in coupling/coupled_stepper.cc), the stable and accurate maximum without.
    unsigned int substeps = 0;

    void validate() const;
  };

  /** @brief Section `steady`: when a frequency point has reached steady state (docs/design.md
   * section 5). */
  struct SteadyParameters
  {
    unsigned int batch_cycles = 10;   ///< whole drive cycles per batch of the batch means (doubled while correlated) [-]
    double       tolerance    = 1e-3; ///< largest standard error of the amplitude, relative [-]

    void validate() const;
  };

  /** @brief Section `sweep`: the stepped-sine frequency list. */
  struct SweepParameters
  {
    std::string frequencies = "30:46:1"; ///< `f1, f2, ...` or `start:stop:step` [Hz]
    SweepMode   mode        = SweepMode::fresh; ///< how the points follow each other
    /// fresh points: the starts each frequency is run from (`steady`, `rest`, `thrown`), comma-separated
    std::string  starts        = "steady, rest";
    unsigned int refine_rounds = 8; ///< most rounds of refinement and other starts (0: the grid only) [-]
    /// each `--check-step` run's fixed length (time/min = time/max), at least what the amplitude's
    /// estimate needs at the lowest checked frequency; 0: the points' own stopping rule [s].
    /// 0 by default: 6 s reads the 15 s difference within its error at the 64 fill's 400mV peak
    /// and flank, but one of three 6 s runs at its 200mV peak on eb-modal was caught in an
    /// excursion (8 % standard error) and the check's error grew to 2.7 % (docs/step-check)
    double check_time = 0.0;

    /** @brief The frequency list [Hz], ascending as written; throws std::invalid_argument. */
    std::vector<double> frequency_list() const;
    /** @brief The starts of `starts`, in order, each once; throws std::invalid_argument. */
    std::vector<PointStart> start_list() const;
    void validate() const;
  };

  /** @brief `pdamp characterize`: the grid of shaken-cavity cells (coupling/fill_characterization.h). */
  struct CharacterizeParameters
  {
    /// the cavity's acceleration amplitude A w^2 / g of each cell: values and `start:stop:step` ranges [-]
    std::string  gamma       = "0.25:4:0.25, 5:20:1";
    std::string  frequencies = "38";  ///< drive frequencies of the cells [Hz]
    unsigned int ring_in     = 10;    ///< whole cycles shaken and discarded before the measured ones [-]
    /// and the ring-in at least this long [s]: a thrown fill falls back to rest in its own time,
    /// not in cycles (docs/characterize/README.md, ring-in)
    double       ring_in_time = 0.25;
    unsigned int cycles      = 32;    ///< most whole cycles measured (batch means over 8 batches) [-]
    /// a cell stops measuring at the first 8, 16, ... cycles where the standard error of M*/m,
    /// hypot(Re, Im), is at most this fraction of |M*/m| (0: always `cycles`) [-]
    double       target_error = 0.02;
    unsigned int seeds       = 1;     ///< fills per cell: particles/seed, +1, ... (an ensemble) [-]
    bool         thrown      = true;  ///< each cell also from a thrown start (dem/thrown_start.h)

    /** @brief The ring-in's whole cycles at `frequency_hz`: ring_in, or more to last ring_in_time. */
    unsigned int ring_in_cycles(double frequency_hz) const;
    /** @brief The Gamma list, as written; throws std::invalid_argument. */
    std::vector<double> gamma_list() const;
    /** @brief The frequency list [Hz], as written; throws std::invalid_argument. */
    std::vector<double> frequency_list() const;
    void validate() const;
  };
} // namespace pdamp::coupling
