#pragma once
/**
 * @file transient_window.h
 * @brief The shortest averaging window a frequency point may stop on (fem/steady_state.h,
 * `min_window`; the calibration: docs/point_convergence/README.md).
 *
 * Whatever the start, the structure carries a free response at its natural frequency f_n that
 * decays no faster than its own damping lets it, with time constant tau = 1 / (zeta omega_n)
 * (2.1 s for the paper's beam at zeta = 0.2 %): the fill only adds damping. Seen by the
 * cycle-wise fit at the drive frequency f, that free response is a beat of period 1 / |f - f_n|
 * that decays with tau; the chaotic fill keeps exciting it, so the amplitude's fluctuations are
 * correlated over about tau too. A window shorter than the beat sees a drift, or, on a crest, a
 * flat stretch that the lag-1 and trend tests cannot tell from steady state. So the window is at
 * least `decay_times` x tau, and at least one beat period where that is longer, up to twice the
 * first bound: a beat slower than that has decayed by e^(-2 decay_times) within one period, a
 * decay rather than a beat, which the first bound covers. With a fill the natural frequency lies
 * between that of the loaded structure (the fill riding along as rigid mass) and of the empty
 * one, so the beat is taken from the nearer end of that band, and is unbounded inside it.
 */
namespace pdamp::coupling
{
  /** @brief The slowest free response a point of a case can carry. */
  struct TransientScales
  {
    double decay_time = 0.0; ///< tau = 1 / (zeta omega_n) of the least damped mode near the drive [s]
    double f_low      = 0.0; ///< lowest natural frequency it may have (the loaded structure) [Hz]
    double f_high     = 0.0; ///< highest (the empty cavity) [Hz]
  };

  /// Decay times the window spans at least (docs/point_convergence/README.md: the coverage of
  /// +-2 standard errors against this factor).
  inline constexpr double window_decay_times = 2.0;

  /**
   * @brief The least averaging window at drive frequency f [s]: max(n tau, min(1/d, 2 n tau)),
   * n = window_decay_times, d the distance of f from [f_low, f_high] (0 inside). 0 when the
   * scales are unknown (decay_time 0).
   */
  double averaging_window(const TransientScales& s, double frequency);
} // namespace pdamp::coupling
