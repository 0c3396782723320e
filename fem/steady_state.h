#pragma once
/**
 * @file steady_state.h
 * @brief Steady state of driven runs (docs/design.md section 5): the signal is cut into windows of
 * whole drive cycles, each window gets its own first-harmonic fit, and the run is steady when
 * the amplitude's estimated distance from its limit (the change between the last two windows
 * plus what its geometric decay still leaves) is below a relative tolerance, once a minimum
 * time has passed; a maximum time ends it regardless. The detector sees samples only; the one
 * driver of a frequency point is coupling/frequency_point.h (structure alone or with a fill).
 */
#include "fem/harmonic_fit.h"
#include "fem/structure.h"

namespace pdamp::fem
{
  /** @brief Window and stop rules (the `steady` and `time` sections without the coupling). */
  struct SteadyOptions
  {
    unsigned int window_cycles = 20;   ///< whole drive cycles per window [-]
    double       tolerance     = 1e-3; ///< relative amplitude change between windows [-]
    double       min_time      = 1.0;  ///< least simulated time, counted from the start [s]
    double       max_time      = 15.0; ///< most simulated time, counted from the start [s]

    /** @brief std::invalid_argument naming `steady/...` or `time/...` for a bad entry. */
    void validate() const;
  };

  /** @brief Feeds on samples (t, x) in time order and says when the signal is steady. */
  class SteadyStateDetector
  {
  public:
    /**
     * @param[in] frequency drive frequency [Hz], positive
     * @param[in] options   window and stop rules (validated)
     * @param[in] start     time of the first window's start; min/max time count from it [s]
     */
    SteadyStateDetector(double frequency, const SteadyOptions& options, double start = 0.0);

    /**
     * @brief Add a sample; closes a window when t passes its end.
     * @param[in] t time [s]
     * @param[in] x the fitted signal (tip displacement) [m]
     * @param[in] y a second signal whose RMS is kept per window (tip acceleration) [any]
     * @return true when the run should stop (steady, or t - start >= max_time)
     */
    bool add(double t, double x, double y = 0.0);

    /** @brief Whether the last closed window met the tolerance after min_time. */
    bool converged() const { return converged_; }
    /** @brief Fit of the last closed window (the current one if none closed yet). */
    HarmonicEstimate estimate() const;
    /** @brief RMS of the second signal over the last closed window (current if none). */
    double rms() const;
    /** @brief Windows closed so far [-]. */
    unsigned int n_windows() const { return n_windows_; }
    /** @brief Estimated relative distance of the last window's amplitude from the steady one:
     * the last change plus what its geometric decay leaves (Aitken) [-] (inf before three windows). */
    double last_change() const { return last_change_; }

  private:
    SteadyOptions    options_;
    double           start_;
    double           window_length_;
    double           window_end_;
    HarmonicFit      fit_;
    HarmonicEstimate last_;
    double           sum_y2_   = 0.0; ///< sum of y^2 in the current window
    unsigned long    n_y_      = 0;   ///< samples in the current window
    double           last_rms_ = 0.0;
    unsigned int     n_windows_   = 0;
    double           last_change_;
    double           last_difference_ = 0.0; ///< signed amplitude change of the last two windows [m]
    bool             converged_   = false;
  };

} // namespace pdamp::fem
