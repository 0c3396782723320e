#pragma once
/**
 * @file steady_state.h
 * @brief Steady state of driven runs by batch means (docs/design.md section 5).
 *
 * A damped point's response is chaotic: once the start transient has gone its first-harmonic
 * amplitude is a stationary random signal, and its mean is what a point reports, with a
 * standard error. The signal is cut into drive cycles and each cycle gets its own
 * first-harmonic fit (its amplitude A_k). The estimate uses the most recent 3/4 of the cycles
 * (the first quarter is the warm-up, which the trend test below guards), cut into batches of
 * `batch_cycles` whole cycles; the mean of the batch means is the amplitude and their spread
 * over sqrt(n_batches) its standard error, widened by sqrt((1 + r)/(1 - r)) for the lag-1
 * correlation r > 0 that is left (the AR(1) variance of a mean), valid when the batches are
 * nearly uncorrelated:
 * - lag-1 correlation of the batch means above 2 / sqrt(n_batches) (the 2.3 % level for
 *   uncorrelated batches): the batches are doubled while at least `min_batches` remain; if
 *   that does not decorrelate them, the standard error is the batch means' whole spread (the
 *   bound for fully correlated batches), so a slow beat or drift is never averaged away;
 * - trend: the means of the first and second half of the batches must agree within twice the
 *   standard error of their difference, or within a fifth of the tolerance (the floor a
 *   deterministic signal needs, whose spread is rounding: a smooth transient's trend of that
 *   size leaves a bias below the tolerance; measured from rest at resonance: 1.09e-3 with a
 *   floor of half the tolerance 1e-3, against 1e-3 asked).
 * The run is steady when min_time has passed, there are at least min_batches batches, no
 * trend, and the standard error is at most `tolerance` times the amplitude; max_time ends it
 * regardless. A linear run in its steady state has equal A_k (to rounding): it stops at the
 * first check after min_time with a standard error near zero. A transient beating with the
 * drive moves A_k with the beat: correlated batches, or a trend, or a spread above the
 * tolerance, each of which keeps it running (the old rule, the change between two windows,
 * stopped on a crest of that beat: +26 % at 37.7 Hz on the 1-sphere curve).
 */
#include "fem/harmonic_fit.h"

#include <vector>

namespace pdamp::fem
{
  /** @brief Batch and stop rules (the `steady` and `time` sections without the coupling). */
  struct SteadyOptions
  {
    unsigned int batch_cycles = 10;   ///< whole drive cycles per batch, before any doubling [-]
    double       tolerance    = 1e-3; ///< largest standard error relative to the amplitude [-]
    double       min_time     = 1.0;  ///< least simulated time, counted from the start [s]
    double       max_time     = 15.0; ///< most simulated time, counted from the start [s]
    /// fewest batches an estimate may rest on [-]: with 10 the spread itself is known to 24 %
    unsigned int min_batches = 10;

    /** @brief std::invalid_argument naming `steady/...` or `time/...` for a bad entry. */
    void validate() const;
  };

  /** @brief A point's amplitude from the cycles used (see the file comment). */
  struct SteadyEstimate
  {
    double           amplitude        = 0.0; ///< mean first-harmonic amplitude of the cycles used [signal]
    double           amplitude_stderr = 0.0; ///< its standard error [signal]
    unsigned int     n_batches        = 0;   ///< batches used [-]
    unsigned int     batch_cycles     = 0;   ///< cycles per batch after doubling [-]
    double           lag1             = 0.0; ///< lag-1 correlation of the batch means [-]
    double           trend            = 0.0; ///< second-half minus first-half batch mean [signal]
    bool             uncorrelated     = false; ///< lag-1 test passed
    bool             no_trend         = false; ///< trend test passed
    unsigned int     first_cycle      = 0;   ///< index of the first cycle used [-]
    unsigned int     n_cycles         = 0;   ///< cycles used [-]
    HarmonicEstimate fit;                    ///< one first-harmonic fit over the cycles used
    double           rms              = 0.0; ///< RMS of the second signal over the cycles used
  };

  /** @brief Feeds on samples (t, x) in time order and says when the signal is steady. */
  class SteadyStateDetector
  {
  public:
    /**
     * @param[in] frequency drive frequency [Hz], positive
     * @param[in] options   batch and stop rules (validated)
     * @param[in] start     time of the first cycle's start; min/max time count from it [s]
     */
    SteadyStateDetector(double frequency, const SteadyOptions& options, double start = 0.0);

    /**
     * @brief Add a sample; closes a cycle when t passes its end.
     * @param[in] t time [s]
     * @param[in] x the fitted signal (tip displacement) [m]
     * @param[in] y a second signal whose RMS is kept (tip acceleration) [any]
     * @return true when the run should stop (steady, or t - start >= max_time)
     */
    bool add(double t, double x, double y = 0.0);

    /** @brief Whether the last check met every rule after min_time. */
    bool converged() const { return converged_; }
    /** @brief The estimate of the last check (after a cycle closed), or of the cycles closed so
     * far if none was made; the current cycle's fit when no cycle has closed. */
    SteadyEstimate estimate() const;
    /** @brief Cycles closed so far [-]. */
    unsigned int n_cycles() const { return static_cast<unsigned int>(cycles_.size()); }

    /** @brief Save or restore every cycle's sums and the cycle in progress (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a(options_, frequency_, start_, cycle_length_, cycle_end_, current_, sum_y2_, n_y_, cycles_, last_, checked_,
        converged_);
    }

  private:
    /** One closed cycle. */
    struct Cycle
    {
      HarmonicFit fit{1.0}; // a restored cycle's frequency is the checkpoint's
      double      amplitude;
      double      sum_y2;
      unsigned long n_y;
      void          checkpoint(StateArchive& a) { a(fit, amplitude, sum_y2, n_y); }
    };
    SteadyEstimate evaluate() const;

    SteadyOptions      options_;
    double             frequency_;
    double             start_;
    double             cycle_length_;
    double             cycle_end_;
    HarmonicFit        current_;
    double             sum_y2_ = 0.0;
    unsigned long      n_y_    = 0;
    std::vector<Cycle> cycles_;
    SteadyEstimate     last_;
    bool               checked_   = false;
    bool               converged_ = false;
  };

} // namespace pdamp::fem
