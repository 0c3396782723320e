#include "fem/steady_state.h"

#include "core/invalid_parameter.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace pdamp::fem
{
  namespace
  {
    /// Checks come when the closed cycles have grown by this factor since the last one: from the
    /// first possible check at ~8 s to 15 s that is 3-4 checks, where every cycle end made 270
    /// (docs/point_convergence/README.md, the coverage with both schedules).
    constexpr double check_growth = 1.2;

    /// The AR(1) widening sqrt((1 + r)/(1 - r)) is taken up to this lag-1 correlation (a factor
    /// 3): beyond it the batches are a smooth curve, not a random sequence, and the widening
    /// would be a guess.
    constexpr double max_widened_lag = 0.8;

    /// The blocking method's longest batches: at least this many (their own spread is then
    /// known to ~35 %, which the Student factor below accounts for).
    constexpr std::size_t blocking_batches = 5;

    /**
     * @brief t_{0.975, nu} / 1.96: the factor that makes +-1.96 (about 2) standard errors the
     * 95 % Student interval of a mean of nu + 1 batch means (nu degrees of freedom).
     */
    double student_factor(const std::size_t nu)
    {
      static constexpr double t975[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                        2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086};
      const double t = nu == 0 ? std::numeric_limits<double>::infinity()
                               : (nu <= 20 ? t975[nu - 1] : 1.96 + 2.4 / static_cast<double>(nu));
      return t / 1.96;
    }

    /** @brief Means of consecutive batches of b values of y ending at y.end(). */
    std::vector<double> batch_means(const std::vector<double>& y, const std::size_t from, const std::size_t b)
    {
      const std::size_t   nb    = (y.size() - from) / b;
      const std::size_t   first = y.size() - nb * b;
      std::vector<double> means(nb, 0.0);
      for (std::size_t j = 0; j < nb; ++j)
      {
        for (std::size_t k = 0; k < b; ++k)
          means[j] += y[first + j * b + k];
        means[j] /= static_cast<double>(b);
      }
      return means;
    }

    /// Parzen's lag window at u = lag / M (Priestley 1981, eq. 6.2.115): non-negative spectra.
    double parzen(const double u)
    {
      return u <= 0.5 ? 1.0 - 6.0 * u * u + 6.0 * u * u * u : 2.0 * std::pow(1.0 - u, 3);
    }

    /**
     * @brief Standard error of the mean of y[first, end) from its spectrum at zero frequency
     * (the comment in evaluate()).
     * @param[in] memory_cycles the signal's memory, f tau [cycles]; 0 for none
     */
    double spectral_stderr(const std::vector<double>& y, const std::size_t first, const double memory_cycles)
    {
      const std::size_t N = y.size() - first;
      const std::size_t M = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(3.0 * memory_cycles)), 2, N / 2);
      double            mean = 0.0;
      for (std::size_t k = first; k < y.size(); ++k)
        mean += y[k];
      mean /= static_cast<double>(N);
      const double phi = memory_cycles > 0.0 ? std::exp(-1.0 / memory_cycles) : 0.0;
      double       S0 = 0.0, weights = 0.0, captured = 0.0, variance = 0.0;
      for (std::size_t l = 0; l < M; ++l)
      {
        double gamma = 0.0;
        for (std::size_t k = first; k + l < y.size(); ++k)
          gamma += (y[k] - mean) * (y[k + l] - mean);
        gamma /= static_cast<double>(N);
        if (l == 0)
          variance = gamma;
        const double w     = parzen(static_cast<double>(l) / static_cast<double>(M));
        const double sides = l == 0 ? 1.0 : 2.0;
        S0 += sides * w * gamma;
        weights += sides * w;
        captured += sides * w * std::pow(phi, static_cast<double>(l));
      }
      const double share = captured * (1.0 - phi) / (1.0 + phi);
      S0 /= (1.0 - weights / static_cast<double>(N)) * share;
      // Degrees of freedom: Parzen's 3.71 N/M, or the number of independent samples the window
      // holds, N gamma_0 / S(0), where that is fewer (a memory as long as the window).
      const double nu = std::min(3.71 * static_cast<double>(N) / static_cast<double>(M),
                                 S0 > 0.0 ? static_cast<double>(N) * variance / S0 : 1e300) - 1.0;
      return std::sqrt(std::max(0.0, S0) / static_cast<double>(N)) *
             student_factor(static_cast<std::size_t>(std::max(1.0, std::floor(nu))));
    }

    double mean_of(const std::vector<double>& v, const std::size_t from = 0)
    {
      double s = 0.0;
      for (std::size_t j = from; j < v.size(); ++j)
        s += v[j];
      return v.size() > from ? s / static_cast<double>(v.size() - from) : 0.0;
    }

  } // namespace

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
    if (!(min_window >= 0.0) || !std::isfinite(min_window))
      reject_parameter("steady window", min_window, "must be finite and not negative");
    if (!(decay_time >= 0.0) || !std::isfinite(decay_time))
      reject_parameter("steady decay time", decay_time, "must be finite and not negative");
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
      cycles_.push_back({current_, e.amplitude, e.phase, sum_y2_, n_y_});
      current_.clear();
      sum_y2_ = 0.0;
      n_y_    = 0;
      // A step longer than a cycle (very coarse dt) skips cycle ends instead of closing
      // cycles with a single sample.
      while (cycle_end_ <= t)
        cycle_end_ += cycle_length_;
      const unsigned int n = n_cycles();
      // The first check once both min_time and the window can be met, then every fifth more cycles.
      if (next_check_ == 0 && t - start_ >= std::max(options_.min_time, options_.min_window))
        next_check_ = n;
      if (next_check_ != 0 && n >= next_check_)
      {
        converged_  = steady(evaluate());
        next_check_ = std::max(n + 1, static_cast<unsigned int>(std::ceil(check_growth * n)));
      }
    }
    current_.add(t, x);
    sum_y2_ += y * y;
    ++n_y_;
    return converged_ || t - start_ >= options_.max_time;
  }

  bool SteadyStateDetector::steady(const SteadyEstimate& e) const
  {
    // Correlated batches are not steady unless even their whole spread (the standard error
    // then) is negligible: a beat or drift longer than the batches is still going on.
    const bool settled = e.uncorrelated || e.amplitude_stderr <= 0.2 * options_.tolerance * e.amplitude;
    return e.long_enough && e.no_trend && settled && e.amplitude_stderr <= options_.tolerance * e.amplitude;
  }

  SteadyEstimate SteadyStateDetector::estimate() const
  {
    if (!cycles_.empty())
      return evaluate();
    SteadyEstimate e;
    e.fit                  = current_.estimate();
    e.amplitude            = e.fit.amplitude;
    e.cycle_mean_amplitude = e.fit.amplitude;
    e.rms                  = n_y_ > 0 ? std::sqrt(sum_y2_ / static_cast<double>(n_y_)) : 0.0;
    e.amplitude_stderr     = std::numeric_limits<double>::infinity();
    return e;
  }

  SteadyEstimate SteadyStateDetector::evaluate() const
  {
    const std::size_t n = cycles_.size();
    SteadyEstimate    r;

    // The direction of the fit over the latest half of the cycles, and every cycle's phasor
    // projected on it.
    HarmonicFit latest(frequency_);
    for (std::size_t k = n / 2; k < n; ++k)
      latest.merge(cycles_[k].fit);
    const double        phase = latest.estimate().phase;
    std::vector<double> y(n);
    for (std::size_t k = 0; k < n; ++k)
      y[k] = cycles_[k].amplitude * std::cos(cycles_[k].phase - phase);

    // Warm-up: the first quarter of the cycles (a start transient decays with the run; MSER,
    // White 1997, cut stationary but strongly correlated signals where a slow fluctuation happened
    // to end and lowered their coverage from 86 % to 75 %: docs/point_convergence/README.md).
    const std::size_t b0   = options_.batch_cycles;
    const std::size_t from = n / 4;
    r.warmup_cycles = static_cast<unsigned int>(from);

    // Batch means over the window. The standard error is the largest over batch sizes doubled
    // from batch_cycles while at least `blocking_batches` remain (the blocking method, Flyvbjerg
    // and Petersen 1989: batches shorter than the signal's memory, ~1 / (zeta omega) for a
    // resonant structure, give too small an error, and the lag-1 test on ~20 batches misses a
    // correlation of ~0.4), each widened for the lag-1 correlation left and scaled to the
    // Student interval of its batch count. The reported batches (and the trend test) are the
    // longest with at least min_batches.
    std::size_t         b = b0;
    std::vector<double> means;
    double              mean = 0.0, spread = 0.0;
    r.amplitude_stderr = 0.0;
    for (; (n - from) / b >= std::min<std::size_t>(blocking_batches, options_.min_batches) || b == b0; b *= 2)
    {
      const std::vector<double> level = batch_means(y, from, b);
      const std::size_t         nb    = level.size();
      const double              m     = mean_of(level);
      double s2 = 0.0, c1 = 0.0;
      for (std::size_t j = 0; j < nb; ++j)
      {
        s2 += (level[j] - m) * (level[j] - m);
        if (j + 1 < nb)
          c1 += (level[j] - m) * (level[j + 1] - m);
      }
      const double sd   = nb > 1 ? std::sqrt(s2 / static_cast<double>(nb - 1)) : 0.0;
      const double lag1 = s2 > 0.0 ? c1 / s2 : 0.0;
      // The AR(1) variance of a mean, var = s^2/n (1 + r)/(1 - r), for the correlation left.
      const double lag = std::clamp(lag1, 0.0, max_widened_lag);
      const double se  = nb < 2 ? std::numeric_limits<double>::infinity()
                                : sd / std::sqrt(static_cast<double>(nb)) * std::sqrt((1.0 + lag) / (1.0 - lag)) *
                                   student_factor(nb - 1);
      r.amplitude_stderr = std::max(r.amplitude_stderr, se);
      if (nb >= options_.min_batches || b == b0)
      {
        means          = level;
        mean           = m;
        spread         = sd;
        r.lag1         = lag1;
        r.n_batches    = static_cast<unsigned int>(nb);
        r.batch_cycles = static_cast<unsigned int>(b);
        r.first_cycle  = static_cast<unsigned int>(n - nb * b);
        r.n_cycles     = static_cast<unsigned int>(nb * b);
        r.uncorrelated = nb >= 2 && lag1 <= 2.0 / std::sqrt(static_cast<double>(nb));
      }
      if (nb < 2)
        break;
    }
    // The structure is a resonator: whatever drives it, the fluctuation of its response at the
    // drive frequency is remembered for about its decay time tau, as long as batches of a
    // fraction of the window, so batch means alone underestimate the error. The error is also
    // taken from the spectrum of y at zero frequency: var(mean) = S(0)/N with
    // S(0) = sum over lags of w(l/M) gamma_l, Parzen's lag window w (non-negative, and it keeps the
    // negative lobes of an oscillating correlation, which lower the error) truncated at
    // M = min(N/2, 3 f tau) cycles. Each gamma_l about the window's own mean is low by
    // var(mean) = S(0)/N, so the sum is low by S(0) W/N, W the weights' sum; and a memory of tau
    // that does not rotate (the drive at the free response's frequency, the worst case) has only
    // the share c = sum_l w(l/M) phi^|l| / sum_l phi^|l| (phi = exp(-1/(f tau))) of its sum within
    // the window's lags. Both are divided out, S(0) = estimate / ((1 - W/N) c): for a rotating
    // memory, whose lobes cancel within M, that overstates S(0) by 1/c, by design. The error
    // carries the Student factor of nu = 3.71 N/M equivalent degrees of freedom (Priestley 1981,
    // section 6.2.3).
    if (r.n_cycles >= 8)
    {
      r.memory_stderr    = spectral_stderr(y, r.first_cycle, options_.decay_time * frequency_);
      r.amplitude_stderr = std::max(r.amplitude_stderr, r.memory_stderr);
    }

    r.long_enough = r.n_batches >= options_.min_batches &&
                    static_cast<double>(r.n_cycles) * cycle_length_ >= options_.min_window * (1.0 - 1e-12);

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
      r.trend              = m2 - m1;
      const double sigma_d = spread * std::sqrt(1.0 / static_cast<double>(h) + 1.0 / static_cast<double>(r.n_batches - h));
      const bool   noise   = std::abs(r.trend) <= 2.0 * sigma_d;
      r.no_trend           = noise || std::abs(r.trend) <= 0.2 * options_.tolerance * std::abs(mean);
      // A trend that only the floor lets through is no fluctuation: the window's mean is off
      // the latest by about that much (a ramp's mean lies its half-difference from its end),
      // so it joins the standard error.
      if (!noise && r.no_trend)
        r.amplitude_stderr = std::max(r.amplitude_stderr, std::abs(r.trend));
    }

    // The one fit, the cycles' mean amplitude and the RMS over the same cycles (all the cycles
    // when there are too few for a batch).
    const std::size_t first = r.n_cycles > 0 ? r.first_cycle : 0;
    HarmonicFit       fit(frequency_);
    double            sum_y2 = 0.0, sum_a = 0.0;
    unsigned long     n_y    = 0;
    for (std::size_t k = first; k < n; ++k)
    {
      fit.merge(cycles_[k].fit);
      sum_y2 += cycles_[k].sum_y2;
      sum_a += cycles_[k].amplitude;
      n_y += cycles_[k].n_y;
    }
    r.fit                  = fit.estimate();
    r.amplitude            = r.fit.amplitude;
    r.cycle_mean_amplitude = sum_a / static_cast<double>(n - first);
    r.rms                  = n_y > 0 ? std::sqrt(sum_y2 / static_cast<double>(n_y)) : 0.0;
    return r;
  }
} // namespace pdamp::fem
