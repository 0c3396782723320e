// Where a sweep refines its grid (coupling/sweep_refinement.h), on curves with known peaks.
#include "core/constants.h"
#include "coupling/sweep_refinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace pdamp::coupling;
using pdamp::two_pi;

namespace
{
  // |H| of m x'' + c x' + k x = sin(w t) at zeta = 0.2 %, f_n = 37.54 Hz (the added-mass beam's
  // first mode), scaled to peak near 1: half-power width 2 zeta f_n = 0.150 Hz.
  constexpr double fn = 37.54, zeta = 2e-3;
  double resonance(const double f)
  {
    const double r = f / fn;
    return 2.0 * zeta / std::hypot(1.0 - r * r, 2.0 * zeta * r);
  }
  // The exact peak of resonance(): f_n sqrt(1 - 2 zeta^2), 1 / sqrt(1 - zeta^2).
  const double peak_f = fn * std::sqrt(1.0 - 2.0 * zeta * zeta);
  const double peak_a = resonance(peak_f);

  /// Refine a curve of `shape` from `grid` round by round until nothing is added (at most 12
  /// rounds); the number of rounds in `rounds`.
  std::vector<CurvePoint> refine(const std::function<double(double)>& shape, std::vector<double> grid, int& rounds,
                                 const double error = 0.0)
  {
    std::vector<CurvePoint> c;
    for (const double f : grid)
      c.push_back({f, shape(f), error});
    for (rounds = 0; rounds < 12; ++rounds)
    {
      std::sort(c.begin(), c.end(), [](const CurvePoint& a, const CurvePoint& b) { return a.frequency < b.frequency; });
      const std::vector<double> add = refinement_frequencies(c);
      if (add.empty())
        break;
      for (const double f : add)
        c.push_back({f, shape(f), error});
    }
    return c;
  }
} // namespace

// The validation grid of the damped cases (36, 37:38:0.2, 39) misses the 0.15 Hz wide resonance
// by up to a third of its height; refined, the peak frequency is bracketed to a tenth of the
// half-power width and the largest point is within 1e-3 of the true peak (the deterministic
// floor of the rule), after a few rounds and a dozen or so points.
TEST(SweepRefinement, FindsALightlyDampedPeakBetweenGridPoints)
{
  int                           rounds = 0;
  const std::vector<CurvePoint> c      = refine(resonance, {36, 37, 37.2, 37.4, 37.6, 37.8, 38, 39}, rounds);
  const CurvePeak               p      = curve_peak(c);
  const double                  width  = 2.0 * zeta * fn;
  ASSERT_TRUE(p.interior);
  EXPECT_LE(p.frequency_bracket, 0.1 * width);
  EXPECT_NEAR(p.frequency, peak_f, 0.1 * width);
  EXPECT_LE(std::abs(p.amplitude / peak_a - 1.0), 1e-3);
  // The width read off the refined curve, by linear interpolation between points at most a tenth
  // of it apart: within 5 %.
  EXPECT_NEAR(p.half_power_width / width, 1.0, 0.05);
  EXPECT_LE(rounds, 8);
  EXPECT_LE(c.size(), 8u + 30u) << "points added: " << c.size() - 8;
  EXPECT_GT(c.size(), 8u);
}

// A jump between two branches (a continuation sweep falling off its upper branch) is bracketed
// to a tenth of the peak's half-power width: the halving stops there, not at the minimum step.
TEST(SweepRefinement, BracketsAJump)
{
  const auto jump  = [](const double f) { return f < 37.63 ? 0.9 + 0.1 * resonance(f) : 0.3; };
  int        rounds = 0;
  const std::vector<CurvePoint> c = refine(jump, {36, 37, 37.2, 37.4, 37.6, 37.8, 38, 39}, rounds);
  double below = 0.0, above = 1e9;
  for (const CurvePoint& q : c)
    if (q.frequency < 37.63)
      below = std::max(below, q.frequency);
    else
      above = std::min(above, q.frequency);
  const double width = curve_peak(c).half_power_width;
  EXPECT_LE(above - below, 0.1 * width + 1e-9);
  EXPECT_GE(above - below, 1e-3);
}

// A peak at the grid's end is not refined (the resonance lies outside the grid), a steep flank
// only down to a tenth of the width the curve shows (its span), and differences within three
// standard errors are noise, not jumps.
TEST(SweepRefinement, LeavesAlonePeaksOutsideTheGridAndNoise)
{
  int                           rounds = 0;
  const std::vector<CurvePoint> flank  = refine(resonance, {36.0, 36.5, 37.0}, rounds);
  const CurvePeak               p      = curve_peak(flank);
  EXPECT_FALSE(p.interior);
  EXPECT_DOUBLE_EQ(p.frequency, 37.0);
  // Intervals above 0.1 Hz (a tenth of the 1 Hz span) where the flank rises by more than a
  // fifth of its top are halved, once or twice: 36.75, 36.875, 36.625 at most.
  EXPECT_LE(flank.size(), 3u + 4u);

  const std::vector<CurvePoint> noisy = {{37.0, 1.00, 0.1}, {37.2, 0.6, 0.1}, {37.4, 1.02, 0.1}, {37.6, 0.95, 0.1}};
  // The peak (37.4) is interior, so its intervals are halved, but the 0.4 drop at 37.2 is within
  // 3 x hypot(0.1, 0.1) = 0.42 and is not refined as a jump: only the peak's two midpoints come.
  const std::vector<double> add = refinement_frequencies(noisy);
  ASSERT_EQ(add.size(), 2u);
  EXPECT_DOUBLE_EQ(add[0], 37.3);
  EXPECT_DOUBLE_EQ(add[1], 37.5);
}

// No new frequency lies closer than min_step to a point there.
TEST(SweepRefinement, KeepsTheMinimumStep)
{
  RefinementRules rules;
  rules.min_step = 0.05;
  const std::vector<CurvePoint> c = {{37.50, 0.5, 0.0}, {37.58, 1.0, 0.0}, {37.66, 0.2, 0.0}};
  // Midpoints 37.54 and 37.62 are 0.04 from their neighbours: refused.
  EXPECT_TRUE(refinement_frequencies(c, rules).empty());
  rules.min_step = 0.01;
  EXPECT_EQ(refinement_frequencies(c, rules).size(), 2u);
}
