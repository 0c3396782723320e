#include "fem/steady_state.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp::fem
{
  void SteadyOptions::validate() const
  {
    if (window_cycles < 1)
      reject_parameter("steady/window_cycles", window_cycles, "must be at least 1");
    if (!(tolerance > 0.0))
      reject_parameter("steady/tolerance", tolerance, "must be positive");
    if (!(min_time >= 0.0))
      reject_parameter("time/min", min_time, "must not be negative");
    if (!(max_time >= min_time) || !std::isfinite(max_time))
      reject_parameter("time/max", max_time, "must be finite and not below time/min");
  }

  SteadyStateDetector::SteadyStateDetector(const double         frequency,
                                           const SteadyOptions& options,
                                           const double         start)
    : options_(options)
    , start_(start)
    , window_length_(options.window_cycles / frequency)
    , window_end_(start + options.window_cycles / frequency)
    , fit_(frequency)
    , last_change_(std::numeric_limits<double>::infinity())
  {
    options_.validate();
  }

  bool SteadyStateDetector::add(const double t, const double x, const double y)
  {
    if (t >= window_end_)
    {
      // The window [end - length, end) is complete: compare its amplitude with the last one.
      const HarmonicEstimate e = fit_.estimate();
      if (n_windows_ > 0)
      {
        // The amplitude still moving by d per window, with d shrinking by q = d / d_previous,
        // has |d| q / (1 - q) left to go (Aitken): a start transient decaying by exp(-zeta w T)
        // per window of length T gives q near 1 at resonance, where |d| alone says "steady"
        // far too early (measured: a 20-cycle window at 38 Hz stopped 2.7e-3 short). A
        // beat (q < 0) is bounded by |d|; a growing change (q >= 1) is not converging at all.
        const double d     = e.amplitude - last_.amplitude;
        const double scale = std::max(e.amplitude, std::numeric_limits<double>::min());
        double       left  = 0.0;
        // Below 1e-6 relative a change is rounding and fit noise, whose ratio q means nothing
        // (a physical transient with zeta = 2e-3 decays by q <= 0.9 per window of >= 20 cycles).
        if (std::abs(d) < 1e-6 * scale)
          left = 0.0;
        else if (n_windows_ > 1 && last_difference_ != 0.0)
        {
          const double q = d / last_difference_;
          left           = q >= 1.0 ? std::numeric_limits<double>::infinity() : (q > 0.0 ? std::abs(d) * q / (1.0 - q) : 0.0);
        }
        else
          left = std::numeric_limits<double>::infinity(); // two changes are needed for q
        last_difference_ = d;
        last_change_     = (std::abs(d) + left) / scale;
        converged_       = last_change_ < options_.tolerance && window_end_ - start_ >= options_.min_time;
      }
      last_     = e;
      last_rms_ = std::sqrt(sum_y2_ / static_cast<double>(n_y_));
      ++n_windows_;
      fit_.clear();
      sum_y2_ = 0.0;
      n_y_    = 0;
      // A step longer than a window (very coarse dt) skips window ends instead of closing
      // windows with a single sample.
      while (window_end_ <= t)
        window_end_ += window_length_;
    }
    fit_.add(t, x);
    sum_y2_ += y * y;
    ++n_y_;
    return converged_ || t - start_ >= options_.max_time;
  }

  HarmonicEstimate SteadyStateDetector::estimate() const
  {
    return n_windows_ > 0 ? last_ : fit_.estimate();
  }

  double SteadyStateDetector::rms() const
  {
    if (n_windows_ > 0)
      return last_rms_;
    return n_y_ > 0 ? std::sqrt(sum_y2_ / static_cast<double>(n_y_)) : 0.0;
  }
} // namespace pdamp::fem
