// The largest cavity acceleration a start can reach (coupling/start_reach.h) against the one
// lightly damped oscillator it describes, integrated through the drive's step.
#include "coupling/start_reach.h"
#include "core/constants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

using pdamp::two_pi;
using pdamp::coupling::drive_step_reach;

namespace
{
  /// x'' + 2 zeta w_n x' + w_n^2 x = f cos(w t + phase), per unit mass.
  struct Oscillator
  {
    double f_n, zeta, force;
    std::complex<double> displacement(const double f) const // steady phasor X
    {
      const double w = two_pi * f, w_n = two_pi * f_n;
      return force / std::complex<double>(w_n * w_n - w * w, 2.0 * zeta * w_n * w);
    }
    std::complex<double> acceleration(const double f) const { return -std::pow(two_pi * f, 2) * displacement(f); }
  };

  /// The largest |x''| over `duration` after the drive steps to f_to from a state whose
  /// displacement phasor at f_from is X (zero: at rest), the drive at phase theta and the phase
  /// kept; RK4 at 2000 steps a drive cycle.
  double largest_acceleration(const Oscillator& o, const std::complex<double> X, const double f_from,
                              const double f_to, const double theta, const double duration)
  {
    const std::complex<double> e = std::polar(1.0, theta);
    double x = (X * e).real(), v = (std::complex<double>(0.0, two_pi * f_from) * X * e).real();
    const double w = two_pi * f_to, w_n = two_pi * o.f_n, dt = 1.0 / (2000.0 * f_to);
    const auto accel = [&](const double t, const double xx, const double vv) {
      return o.force * std::cos(w * t + theta) - 2.0 * o.zeta * w_n * vv - w_n * w_n * xx;
    };
    double largest = 0.0;
    for (double t = 0.0; t < duration; t += dt)
    {
      largest = std::max(largest, std::abs(accel(t, x, v)));
      const double k1x = v, k1v = accel(t, x, v);
      const double k2x = v + 0.5 * dt * k1v, k2v = accel(t + 0.5 * dt, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
      const double k3x = v + 0.5 * dt * k2v, k3v = accel(t + 0.5 * dt, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
      const double k4x = v + dt * k3v, k4v = accel(t + dt, x + dt * k3x, v + dt * k3v);
      x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    return largest;
  }
} // namespace

// From rest at resonance the free response cancels the steady state and beats up to twice it.
TEST(StartReach, FromRestAtTheNaturalFrequencyIsTwiceTheSteadyLevel)
{
  const std::complex<double> a = std::polar(0.7, 0.4);
  EXPECT_NEAR(drive_step_reach(0.0, 37.5, a, 37.5, 37.5), 1.4, 1e-12);
  // from the same steady state there is nothing left to ring
  EXPECT_NEAR(drive_step_reach(a, 37.5, a, 37.5, 37.5), 0.7, 1e-12);
}

// Stepping the drive between two frequencies near a resonance, or starting it from rest, at
// the switch phase that rings most, the oscillator's largest acceleration reaches the bound and
// never exceeds it. The beat |f_to - f_n| = 2-4 Hz brings the two parts into phase within
// 0.5 s (0.6 s run), over which zeta = 1e-5 decays the free response by 0.15 % at most
// (e^{-zeta w_n t}): with 64 switch phases (the worst sampled to 1 - cos(pi / 64) = 0.1 %) the
// bound is met to 0.5 %, and exceeded by no more than RK4's error at 2000 steps a cycle (1e-6).
TEST(StartReach, BoundsAndMeetsTheOscillatorsLargestAcceleration)
{
  const Oscillator o{40.0, 1e-5, 1.0};
  struct Step
  {
    double f_from, f_to;
    bool   from_rest;
  };
  for (const Step s : {Step{36.0, 37.0, false}, Step{37.0, 36.0, false}, Step{43.0, 42.0, false},
                       Step{37.0, 37.0, true}, Step{42.0, 42.0, true}})
  {
    const std::complex<double> a_from = s.from_rest ? 0.0 : o.acceleration(s.f_from);
    const std::complex<double> X_from = s.from_rest ? 0.0 : o.displacement(s.f_from);
    const double bound = drive_step_reach(a_from, s.f_from, o.acceleration(s.f_to), s.f_to, o.f_n);
    double       worst = 0.0;
    for (int k = 0; k < 64; ++k)
    {
      const double theta   = two_pi * k / 64.0;
      const double reached = largest_acceleration(o, X_from, s.f_from, s.f_to, theta, 0.6);
      worst                = std::max(worst, reached);
      EXPECT_LE(reached, bound * (1.0 + 1e-6)) << s.f_from << " -> " << s.f_to << " at " << theta;
    }
    EXPECT_GT(worst, 0.995 * bound) << s.f_from << " -> " << s.f_to;
  }
}
TEST(StartReach, RefusesAFrequencyThatIsNotPositive)
{
  EXPECT_THROW((void)drive_step_reach(1.0, 0.0, 1.0, 37.0, 37.0), std::invalid_argument);
  EXPECT_THROW((void)drive_step_reach(1.0, 37.0, 1.0, 37.0, -1.0), std::invalid_argument);
}
