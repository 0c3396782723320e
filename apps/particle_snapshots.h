#pragma once
/**
 * @file particle_snapshots.h
 * @brief Particle positions at regular times, written to the results file (`snapshots/`) with an
 * XDMF file beside it (FILE.xdmf next to FILE.h5) that ParaView opens as a time series of point
 * clouds carrying `radius` and `velocity` (Point Gaussian or Glyph representation, scaled by
 * `radius`, shows the spheres at their size). Rows are ordered by stable particle id, so a sphere
 * keeps its row however the stepper reorders its arrays.
 */
#include "apps/results_file.h"
#include "dem/particles.h"

#include <vector>

namespace pdamp
{
  /** @brief Collects snapshots no closer than `interval` in time. */
  class ParticleSnapshots
  {
  public:
    /** @param[in] interval least time between snapshots [s]; 0 takes none */
    explicit ParticleSnapshots(double interval);

    /** @brief Keep a snapshot at time t if `interval` has passed since the last one. */
    void offer(double time, const dem::Particles& particles);

    /** @brief Write `snapshots/` into the results file and the XDMF file beside it. */
    void write(ResultsFile& results) const;

    /** @brief Number of snapshots kept. */
    std::size_t size() const { return time_.size(); }

  private:
    double                           interval_;
    std::vector<double>              time_;
    std::vector<double>              radius_;   // by id
    std::vector<std::vector<double>> position_; // per snapshot: n x 3, by id
    std::vector<std::vector<double>> velocity_; // per snapshot: n x 3, by id
  };
} // namespace pdamp
