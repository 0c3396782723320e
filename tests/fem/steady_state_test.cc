// Harmonic fit, steady harmonic runs against the analytic frequency response, and the drive
// calibration.
#include "core/constants.h"
#include "fem/drive_calibration.h"
#include "fem/harmonic_fit.h"
#include "fem/steady_state.h"
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <cmath>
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
    c.structure.model = model;
    c.beam.elements   = elements;
    return c;
  }

  // Damped resonance of the lumped model (peak of the displacement receptance) [Hz].
  double peak_frequency(const StructureInputs& c)
  {
    StructureInputs l   = c;
    l.structure.model = "lumped";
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

// The detector's stop rules: no convergence before min_time, a stop at max_time.
TEST(FemSteadyState, DetectorHonoursMinAndMaxTime)
{
  SteadyOptions o;
  o.window_cycles = 2;
  o.tolerance     = 1e-3;
  o.min_time      = 0.5;
  o.max_time      = 1.0;
  SteadyStateDetector d(40.0, o);
  double              t = 0.0;
  bool                stop = false;
  while (!stop)
  {
    stop = d.add(t, std::sin(2.0 * pi * 40.0 * t));
    if (t < 0.5)
    {
      EXPECT_FALSE(d.converged()) << t;
    }
    t += 1e-4;
  }
  EXPECT_TRUE(d.converged());
  EXPECT_GE(t, 0.5);
  EXPECT_LT(t, 0.56);
  EXPECT_NEAR(d.estimate().amplitude, 1.0, 1e-9);
  SteadyOptions bad = o;
  bad.max_time      = 0.1;
  EXPECT_THROW(SteadyStateDetector(40.0, bad), std::invalid_argument);
}
