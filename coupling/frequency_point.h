#pragma once
/**
 * @file frequency_point.h
 * @brief One point of a frequency response (docs/design.md section 5): the fill settles with the
 * structure at rest, then the harmonic drive runs until the tip's first-harmonic amplitude is
 * steady over windows of whole cycles, within the minimum and maximum times.
 */
#include "core/scene_defaults.h"
#include "coupling/coupled_stepper.h"
#include "fem/steady_state.h"

#include <functional>

namespace pdamp::coupling
{
  /** @brief How a frequency point is run. */
  struct PointSetup
  {
    fem::HarmonicDrive drive;          ///< tip-equivalent amplitude [N] and frequency [Hz]
    /// DEM step (the structure's step when there is no DEM) [s]
    double             dt       = scene_defaults::time_step;
    unsigned int       substeps = 0;   ///< DEM steps per structure step; 0: automatic (coupled_stepper.h)
    double             settle   = 0.05; ///< settling of the fill, structure at rest [s]
    fem::SteadyOptions steady;         ///< windows, tolerance, min and max drive time
    std::function<void(double)> on_progress; ///< fraction of time/max done (may be empty)
    /** @brief Called after each structure step with the time since the drive started [s]. */
    std::function<void(double, const fem::Structure&)> on_step;
  };

  /** @brief What a frequency point reports. */
  struct PointResult
  {
    double frequency_hz          = 0.0;
    double tip_amplitude_m       = 0.0; ///< first-harmonic fit of the last window [m]
    double tip_phase_rad         = 0.0; ///< its phase relative to the drive sin(wt) [rad]
    double tip_amplitude_accel_m = 0.0; ///< tip acceleration RMS x sqrt 2 / w^2 (the paper's test) [m]
    bool   converged             = false;
    double simulated_time_s      = 0.0; ///< drive time, settling excluded [s]
    std::uint64_t steps          = 0;   ///< DEM steps (structure steps without particles), settling included
    double wall_time_s           = 0.0;
    CoupledEnergies per_cycle;          ///< change over the last window, per drive cycle [J]
    CoupledEnergies total;              ///< since the drive started [J]
    unsigned int    substeps = 1;       ///< DEM steps per structure step used [-]
  };

  /**
   * @brief Settle (DEM only, cavity at rest), then drive and couple until steady.
   * @param[in,out] structure at rest at t = 0
   * @param[in,out] particles DEM in the cavity at the structure's rest position, or nullptr
   * @throws std::invalid_argument for a step the structure cannot take (exit 2 in the CLI);
   *         std::runtime_error when the DEM goes unstable (exit 1)
   */
  PointResult run_frequency_point(fem::Structure& structure, dem::DemStepper* particles, const PointSetup& setup);
} // namespace pdamp::coupling
