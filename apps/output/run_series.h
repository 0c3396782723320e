#pragma once
/**
 * @file run_series.h
 * @brief What `pdamp run -o` records while the drive runs (coupling::PointSetup::on_step):
 *
 * - `series/`: time, tip displacement, tip acceleration and the drive force, every m-th
 *   structure step with m chosen for about `samples_per_cycle` samples per drive cycle (50 by
 *   default), so the samples are evenly spaced (the exact interval is `series/sample_interval`).
 *   The drive force is the tip-equivalent force F sin(2 pi f t) (docs/design.md section 1; the
 *   continuum models apply it, scaled, at the stinger);
 * - `beam/` and `snapshots/`: pictures for ParaView of the last `snapshot_cycles` drive cycles
 *   (5 by default) at `snapshots_per_cycle` (20) per cycle, so 100 snapshots at most whatever
 *   the run's length: the beam's nodes deflected (the EB nodes; the lumped model shows its
 *   first-mode shape times its coordinate, fem::Structure::node_deflections) and, with
 *   particles, the spheres (apps/output/particle_snapshots.h);
 * - FILE.xdmf beside FILE.h5: one temporal collection, each time a spatial collection of the
 *   beam (a polyline of its nodes with `deflection`) and the particles (points with `radius`
 *   and `velocity`).
 */
#include "apps/output/particle_snapshots.h"
#include "apps/output/results_file.h"
#include "dem/particles.h"
#include "dem/stepper.h"
#include "fem/structure.h"

#include <cstdint>
#include <vector>

namespace pdamp
{
  /** @brief Sampling of a run's export. */
  struct RunSeriesOptions
  {
    unsigned int samples_per_cycle   = 50; ///< series samples per drive cycle (about) [-]
    unsigned int snapshots_per_cycle = 20; ///< pictures per drive cycle (about) [-]
    unsigned int snapshot_cycles     = 5;  ///< pictures kept of the last this many cycles; 0: none [-]
  };

  /** @brief Records the series and snapshots of one driven run. */
  class RunSeries
  {
  public:
    /**
     * @param[in] frequency       drive frequency f [Hz]
     * @param[in] force_amplitude tip-equivalent drive amplitude F [N]
     * @param[in] structure       at rest at t = 0 (sampled as the first value)
     */
    RunSeries(double frequency, double force_amplitude, const RunSeriesOptions& options,
              const fem::Structure& structure);

    /** @brief After each structure step; fill: the DEM stepper, nullptr without a fill (its
     *  particles are read only at a snapshot). */
    void on_step(double time, const fem::Structure& structure, const dem::DemStepper* fill);

    /** @brief Write `series/`, `beam/`, `snapshots/` and FILE.xdmf beside the results file. */
    void write(ResultsFile& results) const;

    const std::vector<double>& time() const { return time_; }
    const std::vector<double>& tip_displacement() const { return tip_z_; }
    const std::vector<double>& tip_acceleration() const { return tip_a_; }
    const std::vector<double>& drive_force() const { return force_; }
    /** @brief Save or restore what was recorded so far (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a(n_steps_, every_, snapshot_every_, max_snapshots_, sample_interval_, time_, tip_z_, tip_a_, force_, beam_x_,
        snapshot_time_, beam_w_, particles_);
    }

    /** @brief Spacing of the samples, m structure steps [s] (0 before the first step). */
    double sample_interval() const { return sample_interval_; }
    /** @brief Number of snapshots kept. */
    std::size_t n_snapshots() const { return snapshot_time_.size(); }

  private:
    void sample(double time, const fem::Structure& structure);
    void snapshot(double time, const fem::Structure& structure, const dem::DemStepper* fill);

    double           frequency_, force_amplitude_;
    RunSeriesOptions options_;
    std::uint64_t    n_steps_ = 0;
    std::uint64_t    every_ = 0, snapshot_every_ = 0; ///< steps between samples, between snapshots
    std::size_t      max_snapshots_;
    double           sample_interval_ = 0.0;

    std::vector<double> time_, tip_z_, tip_a_, force_;
    std::vector<double>              beam_x_;
    std::vector<double>              snapshot_time_;
    std::vector<std::vector<double>> beam_w_; ///< per snapshot, node deflections
    ParticleSnapshots                particles_;
  };
} // namespace pdamp
