#pragma once
/**
 * @file contact_guard.h
 * @brief Run-time checks of the contacts the loops evaluate (docs/speed-accuracy/README.md):
 * an overlap beyond a stated fraction of the contact's effective radius stops the run (a sphere
 * about to pass through a wall or another sphere: the step is far too coarse, or the run blew
 * up), and contacts that close faster than the step can resolve are counted (a warning). The
 * largest approach speed at which a contact closed is kept per kind: the fastest-impact bound
 * of dem/step_accuracy.h is checked against it (tests/dem/impact_bound_test.cc).
 */
#include "dem/contact_chunk.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace pdamp::dem
{
  /** @brief What the contact loops check, per stepper. */
  struct ContactGuard
  {
    /// Stop when alpha > this times R*. Hertz's overlap at 1 m/s is 0.2 % (wall) to 0.4 % (pair)
    /// of R* for the paper's steel spheres, and grows as v^0.8: 10 % is an impact at ~60-130
    /// m/s, never a resolved contact of a damper.
    static constexpr double overlap_fraction = 0.1;

    /// Approach speeds above which a closing contact gets fewer than warn_steps_per_contact
    /// steps (dem/step_accuracy.h), for pair and wall contacts of the smallest sphere [m/s].
    double fast_pair = std::numeric_limits<double>::infinity();
    double fast_wall = std::numeric_limits<double>::infinity();

    std::uint64_t fast_closings = 0;     ///< contacts that closed faster than that, since the start
    bool          too_deep      = false; ///< an overlap beyond overlap_fraction R* this step
    /// The largest approach speed -v_n at the step a contact closed, since the start [m/s].
    double closing_pair = 0.0, closing_wall = 0.0;

    /**
     * @brief Check one lane: its overlap and, when it has just closed, its approach speed.
     * @param[in]     fast    the kind's fast_pair or fast_wall [m/s]
     * @param[in,out] closing the kind's closing_pair or closing_wall [m/s]
     */
    void check(const ContactChunk& c, const std::size_t k, const bool was_touching, const double fast,
               double& closing) noexcept
    {
      too_deep |= c.overlap[k] > overlap_fraction * c.R_star[k];
      // A select and a max, no branch: this runs for every closed contact of every step.
      const double approach = was_touching ? 0.0 : -c.v_n[k];
      fast_closings += static_cast<std::uint64_t>(approach > fast);
      closing = std::max(closing, approach);
    }
  };
} // namespace pdamp::dem
