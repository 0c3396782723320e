#pragma once
/**
 * @file steady_state.h
 * @brief Steady state of driven runs (docs/design.md section 5; the rule's calibration and the
 * run lengths it gives: docs/point_convergence/README.md).
 *
 * A damped point's response is chaotic: once the start transient has gone its first harmonic
 * is a stationary random signal, and the amplitude of one least-squares fit over the cycles
 * that are steady is what a point reports (docs/design.md section 5), with a standard error.
 * The signal is cut into drive cycles; each cycle gets its own first-harmonic fit, a phasor
 * p_k. The statistic is the projection y_k = Re(p_k conj(u)) of each phasor on the direction u
 * of the fit over the latest half of the cycles: the mean of the y_k over a window is the one
 * fit's amplitude to first order (exactly, for a steady phase). At a check:
 * - warm-up: the first quarter of the cycles is dropped;
 * - the averaging window (the rest) must be at least `min_window` long: the caller sets it from
 *   the slowest free response the point can carry (several decay times 1/(zeta omega) of the
 *   structure, and the beat period 1/|f - f_n|; coupling/transient_window.h), since no test on
 *   the window can see a beat longer than the window;
 * - standard error, the largest of two estimates: batch means (batches of `batch_cycles`
 *   doubled while at least 5 remain, the blocking method, each widened for its lag-1 correlation
 *   and scaled to its Student interval), and the spectrum of y at zero frequency, which knows
 *   that a resonant structure remembers its fluctuations for its decay time `decay_time`
 *   (evaluate(), the comment there);
 * - trend: the means of the first and second half of the batches (the longest batches with at
 *   least `min_batches`) agree within twice the standard error of their difference, or within a
 *   fifth of the tolerance (the floor a deterministic signal needs, whose spread is rounding;
 *   a trend only the floor passes joins the standard error).
 * The run is steady at a check when min_time has passed, the window is long enough with at
 * least min_batches batches, there is no trend, the batches are uncorrelated (or their standard
 * error is a fifth of the tolerance: even fully correlated batches would meet it), and the
 * standard error is at most `tolerance` times the amplitude. Checks are made at the first cycle
 * end after max(min_time, min_window), then whenever the cycles have grown by a fifth, not at
 * every cycle end: each check is another chance to stop on a fluctuation (with a check at every
 * cycle end +-2 standard errors would cover the truth in only ~82 % of runs). max_time ends the run
 * regardless (converged false).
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
    double       min_window  = 0.0;   ///< least length of the averaging window [s]
    /// least memory of the response's fluctuations, the structure's decay time 1/(zeta omega) [s];
    /// 0: none assumed
    double       decay_time  = 0.0;

    /** @brief std::invalid_argument naming `steady/...` or `time/...` for a bad entry. */
    void validate() const;
  };

  /** @brief A point's amplitude from the cycles of its averaging window (see the file comment). */
  struct SteadyEstimate
  {
    double           amplitude        = 0.0; ///< first-harmonic amplitude of one fit over the window [signal]
    double           amplitude_stderr = 0.0; ///< its standard error [signal]
    double           memory_stderr    = 0.0; ///< the part of it from the phasors' AR(1) model [signal]
    double           cycle_mean_amplitude = 0.0; ///< mean of the cycles' own fit amplitudes over the window [signal]
    unsigned int     n_batches        = 0;   ///< batches used [-]
    unsigned int     batch_cycles     = 0;   ///< cycles per batch after doubling [-]
    double           lag1             = 0.0; ///< lag-1 correlation of the batch means [-]
    double           trend            = 0.0; ///< second-half minus first-half batch mean [signal]
    bool             uncorrelated     = false; ///< lag-1 test passed
    bool             no_trend         = false; ///< trend test passed
    bool             long_enough      = false; ///< window at least min_window with min_batches batches
    unsigned int     warmup_cycles    = 0;   ///< cycles the warm-up rule dropped [-]
    unsigned int     first_cycle      = 0;   ///< index of the first cycle used [-]
    unsigned int     n_cycles         = 0;   ///< cycles used [-]
    HarmonicEstimate fit;                    ///< the one first-harmonic fit over the cycles used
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
     * @brief Add a sample; closes a cycle when t passes its end, and checks at the check times.
     * @param[in] t time [s]
     * @param[in] x the fitted signal (tip displacement) [m]
     * @param[in] y a second signal whose RMS is kept (tip acceleration) [any]
     * @return true when the run should stop (steady, or t - start >= max_time)
     */
    bool add(double t, double x, double y = 0.0);

    /** @brief Whether the last check met every rule. */
    bool converged() const { return converged_; }
    /** @brief The estimate over the cycles closed so far (the stopping check's when steady);
     * the current cycle's fit when no cycle has closed. */
    SteadyEstimate estimate() const;
    /** @brief Cycles closed so far [-]. */
    unsigned int n_cycles() const { return static_cast<unsigned int>(cycles_.size()); }

    /** @brief Save or restore every cycle's sums and the cycle in progress (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a(options_, frequency_, start_, cycle_length_, cycle_end_, current_, sum_y2_, n_y_, cycles_, next_check_,
        converged_);
    }

  private:
    /** One closed cycle. */
    struct Cycle
    {
      HarmonicFit   fit{1.0}; // a restored cycle's frequency is the checkpoint's
      double        amplitude;
      double        phase;
      double        sum_y2;
      unsigned long n_y;
      void          checkpoint(StateArchive& a) { a(fit, amplitude, phase, sum_y2, n_y); }
    };
    SteadyEstimate evaluate() const;
    bool           steady(const SteadyEstimate& e) const;

    SteadyOptions      options_;
    double             frequency_;
    double             start_;
    double             cycle_length_;
    double             cycle_end_;
    HarmonicFit        current_;
    double             sum_y2_ = 0.0;
    unsigned long      n_y_    = 0;
    std::vector<Cycle> cycles_;
    unsigned int       next_check_ = 0; ///< cycles at which the next check is due (0: not yet set)
    bool               converged_  = false;
  };

} // namespace pdamp::fem
