// Harmonic fit, steady harmonic runs against the analytic frequency response, and the drive
// calibration.
#include "core/constants.h"
#include "fem/drive_calibration.h"
#include "fem/harmonic_fit.h"
#include "fem/steady_state.h"
#include "fem/structure_factory.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <complex>
#include <stdexcept>
#include <string>

using namespace pdamp::fem;
using pdamp::pi;

namespace
{

  StructureInputs scene(const std::string& model, unsigned int elements)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.beam.elements   = elements;
    return c;
  }

  // Damped resonance of the lumped model (peak of the displacement receptance) [Hz].
  double peak_frequency(const StructureInputs& c)
  {
    StructureInputs l   = c;
    l.structure.model = pdamp::fem::StructureModel::lumped;
    const ModesReport r = describe_modes(l);
    const double      z = r.modes.damping_ratio[0];
    return r.modes.frequencies_hz()[0] * std::sqrt(1.0 - 2.0 * z * z);
  }
} // namespace

// The fit is linear least squares in (c, a, b): a signal of exactly that form is recovered to
// rounding (relative 1e-12) from any sampling that spans a cycle, whole or not.
TEST(FemSteadyState, HarmonicFitRecoversSignal)
{
  HarmonicFit fit(38.0);
  const double amplitude = 2.5e-4, phase = -1.2, mean = 3e-5;
  for (int i = 0; i < 1234; ++i)
  {
    const double t = 0.1 + i * 7.3e-5;
    fit.add(t, mean + amplitude * std::sin(2.0 * pi * 38.0 * t + phase));
  }
  const HarmonicEstimate e = fit.estimate();
  EXPECT_NEAR(e.amplitude / amplitude, 1.0, 1e-12);
  EXPECT_NEAR(e.phase, phase, 1e-12);
  EXPECT_NEAR(e.mean / mean, 1.0, 1e-10);
}

// The fit forms cos and sin of omega t by recurrence between exact syncs (harmonic_fit.h). Its
// normal equations against the plain formula, summed alike, over a run like a coupled point's
// (dt = 0.5 us to t = 10 s, with the times as compensated sums, then a change of spacing): the
// bound 1e-12 relative is a thousand times the angle round-off of omega t itself at t = 10 s
// (ulp(2400 rad) = 4.5e-13 rad) and covers the recurrence's ~32 x 1e-16 between syncs.
TEST(FemSteadyState, HarmonicFitRecurrenceMatchesThePlainBasis)
{
  const double frequency = 37.5, omega = 2.0 * pi * frequency;
  HarmonicFit  fit(frequency);
  double       n_plain[3][3] = {}, r_plain[3] = {};
  double       t = 0.0, carry = 0.0;
  auto sample = [&](const double time)
  {
    const double x = 2e-4 * std::sin(omega * time - 0.7) + 1e-6;
    fit.add(time, x);
    const double g[3] = {1.0, std::cos(omega * time), std::sin(omega * time)};
    for (int a = 0; a < 3; ++a)
    {
      r_plain[a] += g[a] * x;
      for (int b = 0; b < 3; ++b)
        n_plain[a][b] += g[a] * g[b];
    }
  };
  auto advance = [&](const double dt) // Kahan, as the structures' clocks
  {
    const double y = dt - carry, next = t + y;
    carry = (next - t) - y;
    t     = next;
  };
  sample(t);
  for (int k = 0; k < 200000; ++k) // 0.1 s at 0.5 us
  {
    advance(0.5e-6);
    sample(t);
  }
  t = 10.0;
  for (int k = 0; k < 100000; ++k) // at t = 10 s, then a longer step
  {
    advance(k < 50000 ? 0.5e-6 : 1.25e-6);
    sample(t);
  }
  // The estimate of the plain sums, solved as HarmonicFit::estimate solves.
  Eigen::Matrix3d N;
  Eigen::Vector3d r;
  for (int a = 0; a < 3; ++a)
  {
    r[a] = r_plain[a];
    for (int b = 0; b < 3; ++b)
      N(a, b) = n_plain[a][b];
  }
  const Eigen::Vector3d c         = N.ldlt().solve(r);
  const HarmonicEstimate e        = fit.estimate();
  const double           amplitude = std::hypot(c[1], c[2]);
  EXPECT_NEAR(e.amplitude / amplitude, 1.0, 1e-12);
  EXPECT_NEAR(e.phase, std::atan2(c[1], c[2]), 1e-12);
  EXPECT_NEAR(e.mean / c[0], 1.0, 1e-9); // the mean is 1 % of the signal: 1e-12 of the amplitude
}

// 200mV: the tip-equivalent force whose resonant amplitude, from mode 1 at the damped
// resonance, is 0.2 mm; the lumped receptance gives it back to rounding (relative 1e-9: the
// peak frequency formula is exact for one degree of freedom). 400mV is twice that force. The
// EB model, driven at the stinger with the same first-mode force, peaks at 0.2 mm within
// relative 1e-4: the higher modes' share at the tip near 38 Hz is small (measured 1e-5 for 20
// elements), and the peak is searched on a grid of 1e-5 f around the lumped peak (the grid
// misses the true maximum of a Q = 250 resonance by < (1e-5 Q)^2 ~ 6e-6).
TEST(FemSteadyState, CalibratedDriveLevels)
{
  const StructureInputs c  = scene("lumped", 20);
  const double        f0 = calibrated_tip_force(c.beam, c.cavity);
  const auto          l  = make_structure(c);
  const double        fp = peak_frequency(c);
  EXPECT_NEAR(f0 * std::abs(l->tip_receptance(fp)) / 0.2e-3, 1.0, 1e-9);
  EXPECT_EQ(level_tip_force("400mV", 0.0, f0), 2.0 * f0);
  EXPECT_EQ(level_tip_force("200mV", 0.0, f0), f0);
  EXPECT_EQ(level_tip_force("force", 0.7, f0), 0.7);
  EXPECT_THROW(level_tip_force("300mV", 0.0, f0), std::invalid_argument);

  const auto eb = make_structure(scene("eb", 20));
  double     peak = 0.0;
  for (int i = -200; i <= 200; ++i)
    peak = std::max(peak, std::abs(eb->tip_receptance(fp * (1.0 + 1e-5 * i))));
  EXPECT_NEAR(f0 * peak / 0.2e-3, 1.0, 1e-4);
}

// The detector's stop rules: no convergence before min_time, a stop at max_time. A pure sine
// has equal cycle amplitudes: the first check after min_time (with 10 batches of 2 cycles in
// the last 3/4 of the cycles, i.e. after 27 cycles = 0.675 s at 40 Hz) stops it with a standard
// error of rounding size, amplitude to 1e-9.
TEST(FemSteadyState, DetectorHonoursMinAndMaxTime)
{
  SteadyOptions o;
  o.batch_cycles = 2;
  o.tolerance    = 1e-3;
  o.min_time     = 0.8;
  o.max_time     = 2.0;
  SteadyStateDetector d(40.0, o);
  double              t = 0.0;
  bool                stop = false;
  while (!stop)
  {
    stop = d.add(t, std::sin(2.0 * pi * 40.0 * t));
    if (t < 0.8)
    {
      EXPECT_FALSE(d.converged()) << t;
    }
    t += 1e-4;
  }
  EXPECT_TRUE(d.converged());
  EXPECT_GE(t, 0.8);
  EXPECT_LT(t, 0.83);
  EXPECT_NEAR(d.estimate().amplitude, 1.0, 1e-9);
  EXPECT_LT(d.estimate().amplitude_stderr, 1e-9);
  EXPECT_GE(d.estimate().n_batches, 10u);
  SteadyOptions bad = o;
  bad.max_time      = 0.1;
  EXPECT_THROW(SteadyStateDetector(40.0, bad), std::invalid_argument);

  SteadyOptions short_run = o; // max_time before min_batches: stops unconverged
  short_run.min_time      = 0.0;
  short_run.max_time      = 0.3;
  SteadyStateDetector e(40.0, short_run);
  for (t = 0.0; !e.add(t, std::sin(2.0 * pi * 40.0 * t)); t += 1e-4)
    ;
  EXPECT_FALSE(e.converged());
  EXPECT_NEAR(t, 0.3, 2e-4);
}

namespace
{
  // Drive response plus a start transient at the beam's f1 decaying with 1/(zeta omega_1) =
  // 2.1 s: a beat that a window shorter than two decay times stops on far from the steady
  // amplitude (+26 % for the 1-sphere curve at 37.7 Hz).
  double beating(const double t, const double f, const double amplitude, const double transient)
  {
    const double f1 = 38.06, tau = 1.0 / (2e-3 * 2.0 * pi * f1);
    return amplitude * std::sin(2.0 * pi * f * t + 0.3) + transient * std::exp(-t / tau) * std::sin(2.0 * pi * f1 * t);
  }
} // namespace

// A transient that beats with the drive cannot stop the detector on a crest of the beat: at the
// damped cases' settings (2 % tolerance, 2 s minimum, 10-cycle batches) and transients of
// 0.5 to 2 times the steady amplitude, at 36.0, 37.3 and 37.7 Hz (beat periods 0.5 to 2.8 s),
// the reported amplitude is within its stated error, max(2 standard errors, the tolerance), of
// the steady amplitude, and no converged result is more than 2 % off (measured: all converge,
// after 3.7-14.6 s, within 1.5 %).
TEST(FemSteadyState, TransientBeatIsNotMistakenForSteadyState)
{
  SteadyOptions o;
  o.batch_cycles = 10;
  o.tolerance    = 0.02;
  o.min_time     = 2.0;
  o.max_time     = 30.0;
  for (const double f : {36.0, 37.3, 37.7})
    for (const double transient : {0.5, 1.0, 2.0})
    {
      SteadyStateDetector d(f, o);
      double              t = 0.0;
      while (!d.add(t, beating(t, f, 1.0, transient)))
        t += 2e-5;
      const SteadyEstimate e = d.estimate();
      EXPECT_LE(std::abs(e.amplitude - 1.0), std::max(2.0 * e.amplitude_stderr, o.tolerance))
        << f << " Hz, transient " << transient << ": " << e.amplitude << " +- " << e.amplitude_stderr << " after "
        << t << " s";
      if (d.converged())
      {
        EXPECT_LE(std::abs(e.amplitude - 1.0), o.tolerance) << f << " Hz, transient " << transient;
      }
    }
}

// A stationary random amplitude (AR(1) cycle to cycle with correlation 0.8, i.e. ~9 cycles of
// memory): over 200 independent runs the true mean lies within 2 reported standard errors in at
// least 90 % of them (95 % for an exact estimate, +-3 % for 200 runs), and the error is not
// grossly over-stated: the mean absolute error over the mean reported standard error is between
// 0.5 and 1.0. An exact error gives sqrt(2/pi) = 0.80; the reported one is the largest of the
// blocking levels, each scaled to its Student interval (t_0.975 / 1.96 = 1.3 for 5 batches), so
// it is larger by design (measured 0.59, coverage 99 %; without decay_time the spectral estimate
// adds nothing here).
TEST(FemSteadyState, BatchMeansGiveAnHonestStandardError)
{
  SteadyOptions o;
  o.batch_cycles = 10;
  o.tolerance    = 1e-3; // never met: each run goes to max_time
  o.min_time     = 0.0;
  o.max_time     = 8.0;
  const double f = 37.5, rho = 0.8, noise = 0.05;
  std::uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const auto gaussian = [&] { return std::sqrt(-2.0 * std::log(1.0 - uniform())) * std::cos(2.0 * pi * uniform()); };
  int    covered = 0;
  double abs_error = 0.0, reported = 0.0;
  const int runs = 200;
  for (int run = 0; run < runs; ++run)
  {
    SteadyStateDetector d(f, o);
    double              a = 0.0; // the AR(1) deviation of this cycle's amplitude
    long                cycle = -1;
    for (long k = 0;; ++k)
    {
      const double t = static_cast<double>(k) * 1e-4;
      const long   c = static_cast<long>(std::floor(t * f));
      if (c != cycle)
      {
        a     = rho * a + std::sqrt(1.0 - rho * rho) * noise * gaussian();
        cycle = c;
      }
      if (d.add(t, (1.0 + a) * std::sin(2.0 * pi * f * t)))
        break;
    }
    const SteadyEstimate e = d.estimate();
    covered += std::abs(e.amplitude - 1.0) <= 2.0 * e.amplitude_stderr;
    abs_error += std::abs(e.amplitude - 1.0);
    reported += e.amplitude_stderr;
  }
  EXPECT_GE(covered, static_cast<int>(0.90 * runs)) << covered << " of " << runs;
  EXPECT_GE(abs_error / reported, 0.5);
  EXPECT_LE(abs_error / reported, 1.0);
}
