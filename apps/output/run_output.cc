#include "apps/output/run_output.h"

#include "apps/output/case_resolution.h"
#include "apps/output/point_summary.h"

#include <iostream>
#include <limits>

namespace pdamp
{
  JsonObject run_summary(const coupling::PointResult& r, const coupling::DampedStructure& coupled)
  {
    JsonObject summary = point_summary(r);
    add_resolution(summary, coupled);
    summary.add("model", option_keyword(coupled.model())).add("tip_force_n", coupled.tip_force());
    // What the impact bound held against (settling included): null without a simulated fill.
    const double none = std::numeric_limits<double>::quiet_NaN();
    const dem::ClosingSpeeds closing = coupled.fill() != nullptr ? coupled.fill()->largest_closing_speeds()
                                                                 : dem::ClosingSpeeds{none, none};
    summary.add("largest_wall_closing_speed_m_s", closing.wall).add("largest_pair_closing_speed_m_s", closing.pair);
    return summary;
  }

  void print_run(const coupling::PointResult& r, const coupling::DampedStructure& coupled)
  {
    std::cout << option_keyword(coupled.model()) << (coupled.has_particles() ? " + damper" : "") << " at " << r.frequency_hz
              << " Hz, tip force " << coupled.tip_force() << " N: tip amplitude " << r.tip_amplitude_m
              << " +- " << r.tip_amplitude_stderr_m << " m, phase " << r.tip_phase_rad << " rad, " << (r.converged ? "steady" : "NOT steady")
              << " after " << r.simulated_time_s << " s (" << r.steps << " steps, " << r.wall_time_s
              << " s wall), energy residual " << r.total.residual() << " J of " << r.total.drive_work
              << " J put in\n";
  }
} // namespace pdamp
