// The sweep's step check (coupling/step_check.h): which points it runs again, which runs it
// needs, and the paired difference with its standard error.
#include "coupling/step_check.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::coupling;

namespace
{
  PointResult point(const double amplitude, const double error, const PointFill model = PointFill::dem)
  {
    PointResult r;
    r.tip_amplitude_m        = amplitude;
    r.tip_amplitude_stderr_m = error;
    r.fill_model             = model;
    return r;
  }
} // namespace

// A fresh curve: the peak is the largest point, the flank the point nearest A_peak / sqrt 2
// (0.707), here 0.72 at 37.2 Hz rather than 0.5 or 0.9, a rigid point as well as a DEM one
// (0.71 over 0.6 on the second curve). Each curve is checked from its own start; the thrown
// points are no curve.
TEST(StepCheck, PeakAndTheFlankPointNearestTheHalfPowerLevel)
{
  const std::vector<PointStart> starts = {PointStart::steady, PointStart::rest};
  std::vector<SweepPoint> plan = plan_sweep({37.0, 37.2, 37.4, 37.6}, SweepMode::fresh, starts);
  // Frequency by frequency, each from both starts: steady at 2i, rest at 2i + 1.
  ASSERT_EQ(plan.size(), 8u);
  ASSERT_EQ(plan[2].start, PointStart::steady);
  ASSERT_EQ(plan[3].start, PointStart::rest);
  std::vector<PointResult> results = {point(0.5, 1e-3),  point(0.5, 1e-3), point(0.72, 1e-3),
                                      point(0.71, 1e-3, PointFill::rigid), point(1.0, 1e-3), point(0.6, 1e-3),
                                      point(0.9, 1e-3), point(1.0, 1e-3)};
  plan.push_back({37.4, 0, 8, true, PointStart::thrown, 1, -1});
  results.push_back(point(2.0, 1e-3));
  const auto t = step_check_targets(plan, results, starts);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_TRUE(t[0].peak);
  EXPECT_EQ(t[0].point, 4u);
  EXPECT_EQ(t[0].start, PointStart::steady);
  EXPECT_FALSE(t[1].peak);
  EXPECT_EQ(t[1].point, 2u);
  EXPECT_EQ(t[1].frequency, 37.2);
  EXPECT_EQ(t[2].point, 7u);
  EXPECT_EQ(t[2].start, PointStart::rest);
  EXPECT_EQ(t[3].point, 3u); // the rigid 0.71, nearer the level than the DEM 0.6
  EXPECT_EQ(t[3].fill_model, PointFill::rigid);
  EXPECT_EQ(t[2].curve, t[3].curve);
  EXPECT_NE(t[0].curve, t[2].curve);

  // Runs: the curve's own point stands for the first fill's full-step run.
  const auto runs = step_check_runs(t, plan);
  ASSERT_EQ(runs.size(), 4u * (2 * step_check_fills - 1));
  EXPECT_EQ(runs[0].target, 0u);
  EXPECT_FALSE(runs[0].half);
  EXPECT_EQ(runs[0].fill, 1u);
  EXPECT_TRUE(runs[2].half);
  EXPECT_EQ(runs[2].fill, 0u);
  // Runs of a fixed length (sweep/check_time) share no curve point's window: every fill runs.
  const auto fixed = step_check_runs(t, plan, false);
  ASSERT_EQ(fixed.size(), 4u * 2 * step_check_fills);
  EXPECT_FALSE(fixed[0].half);
  EXPECT_EQ(fixed[0].fill, 0u);
}

// A fixed run length is sweep/check_time, or longer where the lowest checked frequency needs
// 10 batches of 10 cycles after the first quarter (4/3 x 100 + 1 cycles: 3.58 s at 37.5 Hz,
// 0.56 s at 240 Hz); 0 keeps the points' rule.
TEST(StepCheck, RunLengthCoversTheAmplitudesEstimate)
{
  std::vector<StepCheckTarget> t(2);
  t[0].frequency = 37.6;
  t[1].frequency = 37.5;
  EXPECT_DOUBLE_EQ(step_check_run_length(t, 6.0, 10, 10), 6.0);
  EXPECT_NEAR(step_check_run_length(t, 2.0, 10, 10), (400.0 / 3.0 + 1.0) / 37.5, 1e-12);
  t[0].frequency = t[1].frequency = 240.0;
  EXPECT_DOUBLE_EQ(step_check_run_length(t, 2.0, 10, 10), 2.0);
  EXPECT_EQ(step_check_run_length(t, 0.0, 10, 10), 0.0);
  EXPECT_EQ(step_check_run_length({}, 6.0, 10, 10), 0.0);
}

// A continuation: its points are checked from the steady start, each fill at both steps (a
// continued point's state is its branch's, which no fresh run reproduces), with the fill model
// the point ran. The two branches' common peak is run once; their flanks, both at 37.4 Hz, do
// not share runs: the increasing branch rode there rigid, the decreasing one came down as DEM.
TEST(StepCheck, ContinuedPointsAreCheckedFromTheSteadyStart)
{
  const auto plan = plan_sweep({37.0, 37.2, 37.4}, SweepMode::both, {PointStart::rest});
  // Up: 37.0, 37.2, 37.4 (0-2); down: 37.4, 37.2, 37.0 (3-5).
  const std::vector<PointResult> results = {point(0.5, 1e-3), point(1.0, 1e-3), point(0.8, 1e-3, PointFill::rigid),
                                            point(0.75, 1e-3), point(1.0, 1e-3), point(0.5, 1e-3)};
  const auto t = step_check_targets(plan, results, {PointStart::rest});
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].point, 1u);
  EXPECT_EQ(t[0].start, PointStart::steady);
  EXPECT_EQ(t[1].point, 2u); // the rigid 0.8, nearer the half-power level than 0.5
  EXPECT_EQ(t[1].fill_model, PointFill::rigid);
  EXPECT_EQ(t[2].point, 4u);
  EXPECT_EQ(t[3].point, 3u); // 37.4 Hz as DEM, where the increasing branch rode rigid
  EXPECT_EQ(t[3].fill_model, PointFill::dem);
  EXPECT_EQ(step_check_source(t, 2), 0u); // the common peak
  EXPECT_EQ(step_check_source(t, 3), 3u);
  const auto runs = step_check_runs(t, plan);
  EXPECT_EQ(runs.size(), 3u * 2 * step_check_fills);
  // A curve of one point has no flank.
  const auto single = plan_sweep({37.0}, SweepMode::fresh);
  EXPECT_EQ(step_check_targets(single, {point(1.0, 0.0)}, {PointStart::steady}).size(), 1u);
  EXPECT_THROW(step_check_targets(single, {}, {PointStart::steady}), std::invalid_argument);
}

// The paired difference: the mean of half - full; its error the larger of the differences'
// spread / sqrt n and the windows' root sum / n.
TEST(StepCheck, PairedDifferenceAndItsStandardError)
{
  // Differences 0.01, 0.02, 0.03: mean 0.02, sample sd 0.01, spread error 0.01 / sqrt 3.
  const std::vector<PointResult> full = {point(1.00, 1e-4), point(1.10, 1e-4), point(0.90, 1e-4)};
  const std::vector<PointResult> half = {point(1.01, 1e-4), point(1.12, 1e-4), point(0.93, 1e-4)};
  const StepDifference d = paired_step_difference(full, half);
  EXPECT_NEAR(d.difference, 0.02, 1e-14);
  EXPECT_NEAR(d.standard_error, 0.01 / std::sqrt(3.0), 1e-14);
  EXPECT_EQ(d.spread_error, d.standard_error);
  EXPECT_NEAR(d.relative, 0.02, 1e-14);
  // Equal differences: the windows' errors, sqrt(6 x 0.01^2) / 3.
  const std::vector<PointResult> f2 = {point(1.0, 0.01), point(1.1, 0.01), point(0.9, 0.01)};
  const std::vector<PointResult> h2 = {point(1.01, 0.01), point(1.11, 0.01), point(0.91, 0.01)};
  const StepDifference e = paired_step_difference(f2, h2);
  EXPECT_NEAR(e.difference, 0.01, 1e-14);
  EXPECT_NEAR(e.standard_error, std::sqrt(6e-4) / 3.0, 1e-14);
  EXPECT_LT(e.spread_error, 1e-14); // equal differences: no spread
  EXPECT_THROW(paired_step_difference(full, {half[0], half[1]}), std::invalid_argument);
  EXPECT_THROW(paired_step_difference({full[0]}, {half[0]}), std::invalid_argument);
}
