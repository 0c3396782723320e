#pragma once
/**
 * @file particle_snapshots.h
 * @brief Particle positions at regular times, written to the results file (`snapshots/`) with an
 * XDMF file beside it (FILE.xdmf next to FILE.h5) that ParaView opens as a time series of point
 * clouds carrying `radius` and `velocity` (Point Gaussian or Glyph representation, scaled by
 * `radius`, shows the spheres at their size). Rows are ordered by stable particle id, so a sphere
 * keeps its row however the stepper reorders its arrays. Each sphere is a vertex cell (the Xdmf3
 * readers make cells only from an explicit connectivity, `snapshots/vertices`), and the cavity
 * is drawn beside them as its 12 edges at its pose of each snapshot (`snapshots/cavity_corners_k`).
 */
#include "core/state_archive.h"
#include "apps/output/results_file.h"
#include "dem/box_cavity.h"
#include "dem/particles.h"

#include <ostream>
#include <string>
#include <vector>

namespace pdamp
{
  /** @brief Collects snapshots no closer than `interval` in time. */
  class ParticleSnapshots
  {
  public:
    /**
     * @param[in] interval least time between snapshots [s]; 0 takes none
     * @param[in] max_kept keep only the latest this many (the oldest is dropped); 0: all
     */
    explicit ParticleSnapshots(double interval, std::size_t max_kept = 0);

    /** @brief Keep a snapshot at time t if `interval` has passed since the last one, with the
     *  cavity's pose then. */
    void offer(double time, const dem::Particles& particles, const dem::BoxCavity& cavity);

    /** @brief Keep a snapshot at time t, whatever the interval (a caller with its own clock). */
    void take(double time, const dem::Particles& particles, const dem::BoxCavity& cavity);

    /** @brief Write `snapshots/` into the results file and the XDMF file beside it. */
    void write(ResultsFile& results) const;

    /** @brief Only the datasets `snapshots/time`, `radius`, `vertices`, `position_k`, `velocity_k`,
     *  `cavity_corners_k` (k from 0, oldest first). */
    void write_datasets(ResultsFile& results) const;

    /**
     * @brief The XDMF 3 `Uniform` grid of snapshot k (a Polyvertex with `radius` and `velocity`)
     * reading from the HDF5 file `h5_name` (the name as seen from the XDMF file's folder).
     * @param[in] with_time add the snapshot's `<Time>` (not inside a spatial collection that has it)
     */
    void write_xdmf_grid(std::ostream& xdmf, std::size_t k, const std::string& h5_name, const std::string& grid_name,
                         const std::string& indent, bool with_time) const;

    /** @brief The XDMF 3 `Uniform` grid `cavity` of snapshot k: the box's 12 edges (a Polyline of
     *  12 two-node cells over its 8 corners). @param[in] with_time as for write_xdmf_grid() */
    void write_xdmf_cavity(std::ostream& xdmf, std::size_t k, const std::string& h5_name, const std::string& indent,
                           bool with_time) const;

    /** @brief Number of snapshots kept. */
    std::size_t size() const { return time_.size(); }
    /** @brief Time of snapshot k [s]. */
    double time(const std::size_t k) const { return time_[k]; }

    /** @brief Save or restore the snapshots taken (core/state_archive.h). */
    void checkpoint(StateArchive& a) { a(interval_, max_kept_, time_, radius_, position_, velocity_, corners_); }

  private:
    double                           interval_;
    std::size_t                      max_kept_;
    std::vector<double>              time_;
    std::vector<double>              radius_;   // by id
    std::vector<std::vector<double>> position_; // per snapshot: n x 3, by id
    std::vector<std::vector<double>> velocity_; // per snapshot: n x 3, by id
    std::vector<std::vector<double>> corners_;  // per snapshot: the cavity's 8 inside corners x 3, world frame
  };
} // namespace pdamp
