#include "fem/steady_state.h"

#include "core/invalid_parameter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp::fem
{
  void SteadyOptions::validate() const
  {
    if (batch_cycles < 1)
      reject_parameter("steady/batch_cycles", batch_cycles, "must be at least 1");
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
      reject_parameter("steady/tolerance", tolerance, "must be positive and finite");
    if (min_batches < 4)
      reject_parameter("steady/min_batches", min_batches, "must be at least 4 (two per half for the trend test)");
    if (!(min_time >= 0.0) || !std::isfinite(min_time))
      reject_parameter("time/min", min_time, "must be finite and not negative");
    if (!(max_time >= min_time) || !std::isfinite(max_time))
      reject_parameter("time/max", max_time, "must be finite and not below time/min");
  }

  SteadyStateDetector::SteadyStateDetector(const double frequency, const SteadyOptions& options, const double start)
    : options_(options)
    , frequency_(frequency)
    , start_(start)
    , cycle_length_(1.0 / frequency)
    , cycle_end_(start + 1.0 / frequency)
    , current_(frequency)
  {
    options_.validate();
  }

  bool SteadyStateDetector::add(const double t, const double x, const double y)
  {
    if (t >= cycle_end_)
    {
      const HarmonicEstimate e = current_.estimate();
      cycles_.push_back({current_, e.amplitude, sum_y2_, n_y_});
      current_.clear();
      sum_y2_ = 0.0;
      n_y_    = 0;
      // A step longer than a cycle (very coarse dt) skips cycle ends instead of closing
      // cycles with a single sample.
      while (cycle_end_ <= t)
        cycle_end_ += cycle_length_;
      last_      = evaluate();
      checked_   = true;
      converged_ = t - start_ >= options_.min_time && last_.n_batches >= options_.min_batches && last_.no_trend &&
                   last_.amplitude_stderr <= options_.tolerance * last_.amplitude;
    }
    current_.add(t, x);
    sum_y2_ += y * y;
    ++n_y_;
    return converged_ || t - start_ >= options_.max_time;
  }

  SteadyEstimate SteadyStateDetector::estimate() const
  {
    if (checked_)
      return last_;
    SteadyEstimate e;
    e.fit       = current_.estimate();
    e.amplitude = e.fit.amplitude;
    e.rms       = n_y_ > 0 ? std::sqrt(sum_y2_ / static_cast<double>(n_y_)) : 0.0;
    e.amplitude_stderr = std::numeric_limits<double>::infinity();
    return e;
  }

  SteadyEstimate SteadyStateDetector::evaluate() const
  {
    const std::size_t n      = cycles_.size();
    const std::size_t usable = n - n / 4; // the first quarter is the warm-up
    SteadyEstimate    r;

    // Batches: start at batch_cycles, double while correlated and enough batches remain.
    std::size_t         b = options_.batch_cycles;
    std::vector<double> means;
    double              mean = 0.0, spread = 0.0;
    for (;;)
    {
      const std::size_t nb = usable / b;
      means.assign(nb, 0.0);
      const std::size_t first = n - nb * b;
      for (std::size_t j = 0; j < nb; ++j)
      {
        for (std::size_t k = 0; k < b; ++k)
          means[j] += cycles_[first + j * b + k].amplitude;
        means[j] /= static_cast<double>(b);
      }
      mean = 0.0;
      for (const double m : means)
        mean += m;
      mean = nb > 0 ? mean / static_cast<double>(nb) : 0.0;
      double s2 = 0.0, c1 = 0.0;
      for (std::size_t j = 0; j < nb; ++j)
      {
        s2 += (means[j] - mean) * (means[j] - mean);
        if (j + 1 < nb)
          c1 += (means[j] - mean) * (means[j + 1] - mean);
      }
      spread         = nb > 1 ? std::sqrt(s2 / static_cast<double>(nb - 1)) : 0.0;
      r.lag1         = s2 > 0.0 ? c1 / s2 : 0.0;
      r.n_batches    = static_cast<unsigned int>(nb);
      r.batch_cycles = static_cast<unsigned int>(b);
      r.first_cycle  = static_cast<unsigned int>(first);
      r.n_cycles     = static_cast<unsigned int>(nb * b);
      r.uncorrelated = nb >= 2 && r.lag1 <= 2.0 / std::sqrt(static_cast<double>(nb));
      if (r.uncorrelated || usable / (2 * b) < options_.min_batches)
        break;
      b *= 2;
    }
    const double nb = static_cast<double>(r.n_batches);
    r.amplitude     = mean;
    if (r.n_batches < 2)
      r.amplitude_stderr = std::numeric_limits<double>::infinity();
    else
      // Uncorrelated within the test's power, the lag-1 correlation left still widens the error:
      // for an AR(1) sequence of batch means var(mean) = s^2/n (1 + r)/(1 - r).
      r.amplitude_stderr = r.uncorrelated ? spread / std::sqrt(nb) * std::sqrt((1.0 + std::max(0.0, r.lag1)) /
                                                                              (1.0 - std::max(0.0, r.lag1)))
                                          : spread;

    // Trend: first against second half of the batches.
    if (r.n_batches >= 4)
    {
      const std::size_t h  = r.n_batches / 2;
      double            m1 = 0.0, m2 = 0.0;
      for (std::size_t j = 0; j < h; ++j)
        m1 += means[j];
      for (std::size_t j = h; j < r.n_batches; ++j)
        m2 += means[j];
      m1 /= static_cast<double>(h);
      m2 /= static_cast<double>(r.n_batches - h);
      r.trend               = m2 - m1;
      const double sigma_d  = spread * std::sqrt(1.0 / static_cast<double>(h) + 1.0 / static_cast<double>(r.n_batches - h));
      r.no_trend            = std::abs(r.trend) <= std::max(2.0 * sigma_d, 0.2 * options_.tolerance * std::abs(mean));
    }

    // The fit and the RMS over the same cycles.
    HarmonicFit   fit(frequency_);
    double        sum_y2 = 0.0;
    unsigned long n_y    = 0;
    for (std::size_t k = r.first_cycle; k < n; ++k)
    {
      fit.merge(cycles_[k].fit);
      sum_y2 += cycles_[k].sum_y2;
      n_y += cycles_[k].n_y;
    }
    if (r.n_cycles > 0)
    {
      r.fit = fit.estimate();
      r.rms = std::sqrt(sum_y2 / static_cast<double>(n_y));
    }
    else
    {
      // Too few cycles for one batch: the cycles so far.
      HarmonicFit all(frequency_);
      for (const Cycle& c : cycles_)
      {
        all.merge(c.fit);
        sum_y2 += c.sum_y2;
        n_y += c.n_y;
      }
      r.fit       = all.estimate();
      r.amplitude = r.fit.amplitude;
      r.rms       = std::sqrt(sum_y2 / static_cast<double>(n_y));
    }
    return r;
  }
} // namespace pdamp::fem
