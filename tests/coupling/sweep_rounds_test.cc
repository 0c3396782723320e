// What later rounds of a sweep add (coupling/sweep_rounds.h).
#include "coupling/sweep_rounds.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::coupling;

namespace
{
  PointOutcome riding(const double a) { return {a, 1e-3 * a, PointRegime::ride_along}; }
  PointOutcome bouncing(const double a, const double e) { return {a, e, PointRegime::bouncing}; }
} // namespace

// Agreement: same regime and amplitudes within three standard errors of the difference (or
// 1e-3 of the larger for deterministic points).
TEST(SweepRounds, SameOutcomeNeedsTheSameRegimeAndAgreeingAmplitudes)
{
  EXPECT_TRUE(same_outcome(bouncing(1.0, 0.01), bouncing(1.04, 0.01)));  // 0.04 < 3 x 0.0141
  EXPECT_FALSE(same_outcome(bouncing(1.0, 0.01), bouncing(1.05, 0.01))); // 0.05 > 0.042
  EXPECT_FALSE(same_outcome(riding(1.0), bouncing(1.0, 0.01)));
  EXPECT_TRUE(same_outcome({1.0, 0.0, PointRegime::ride_along}, {1.0009, 0.0, PointRegime::ride_along}));
}

// Where the steady and the rest start of a frequency disagree, the next round throws the fill
// there once; where they agree it does not, and a thrown point is never added twice.
TEST(SweepRounds, DisagreeingStartsGetAThrownStart)
{
  const std::vector<PointStart> starts = {PointStart::steady, PointStart::rest};
  auto plan = plan_sweep({37.6, 37.7}, SweepMode::fresh, starts);
  std::vector<PointOutcome> outcomes = {riding(0.17), bouncing(0.12, 0.01), riding(0.10), riding(0.10)};
  RefinementRules none;
  none.jump_fraction = 10.0; // no refinement here: only the starts are looked at
  none.peak_resolution = 1e9;
  auto added = next_round(plan, outcomes, starts, none, 1);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0].frequency, 37.6);
  EXPECT_EQ(added[0].start, PointStart::thrown);
  EXPECT_TRUE(added[0].fresh_start);
  EXPECT_EQ(added[0].round, 1u);
  EXPECT_EQ(added[0].branch, 4u);
  plan.push_back(added[0]);
  outcomes.push_back(bouncing(0.125, 0.01));
  EXPECT_TRUE(next_round(plan, outcomes, starts, none, 2).empty());
  // The thrown point joins the rest start's outcome at 37.6 Hz.
  const auto index = outcome_indices(plan, outcomes);
  EXPECT_EQ(index[0], 0u);
  EXPECT_EQ(index[1], 1u);
  EXPECT_EQ(index[4], 1u);
  EXPECT_EQ(index[3], 0u);
}

// Refinement of a continuation branch: each new point continues from the branch's point just
// before it in the branch's direction.
TEST(SweepRounds, ContinuationRefinementContinuesFromThePointBefore)
{
  const auto plan = plan_sweep({37.0, 37.2, 37.4, 37.6}, SweepMode::both);
  // Up: 37.0 37.2 37.4 37.6 (indices 0-3); down: 37.6 37.4 37.2 37.0 (4-7). A jump between 37.2
  // and 37.4 on both branches.
  std::vector<PointOutcome> outcomes = {riding(0.1), riding(0.2), riding(1.0), riding(0.3),
                                        riding(0.3), riding(1.0), riding(0.2), riding(0.1)};
  const auto added = next_round(plan, outcomes, {PointStart::steady}, {}, 1);
  bool up_seen = false, down_seen = false;
  for (const auto& s : added)
  {
    EXPECT_FALSE(s.fresh_start);
    if (s.direction > 0 && std::abs(s.frequency - 37.3) < 1e-12)
    {
      up_seen = true;
      EXPECT_EQ(s.predecessor, 1); // 37.2 Hz up
      EXPECT_EQ(s.branch, 0u);
    }
    if (s.direction < 0 && std::abs(s.frequency - 37.3) < 1e-12)
    {
      down_seen = true;
      EXPECT_EQ(s.predecessor, 5); // 37.4 Hz down
      EXPECT_EQ(s.branch, 1u);
    }
  }
  EXPECT_TRUE(up_seen);
  EXPECT_TRUE(down_seen);
}

// Curves: fresh points by start, continued ones by branch, each sorted by frequency.
TEST(SweepRounds, CurvesAreStartsAndBranches)
{
  auto plan = plan_sweep({38.0, 37.0}, SweepMode::fresh, {PointStart::steady, PointStart::rest});
  const auto curves = sweep_curves(plan);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0], (std::vector<std::size_t>{2, 0})); // steady: 37 then 38 Hz
  EXPECT_EQ(curves[1], (std::vector<std::size_t>{3, 1}));
}
