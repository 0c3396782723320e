// The sweep's points and branches (coupling/sweep_plan.h).
#include "coupling/sweep_plan.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pdamp::coupling;

TEST(SweepPlan, FreshPointsAreIndependentBranches)
{
  const auto plan = plan_sweep({38.0, 36.0, 40.0}, SweepMode::fresh);
  ASSERT_EQ(plan.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
  {
    EXPECT_EQ(plan[k].branch, k);
    EXPECT_TRUE(plan[k].fresh_start);
    EXPECT_EQ(plan[k].direction, 0);
  }
  EXPECT_EQ(plan[0].frequency, 38.0); // as written
}

TEST(SweepPlan, BothIsAnIncreasingThenADecreasingContinuation)
{
  const auto plan = plan_sweep({38.0, 36.0, 40.0}, SweepMode::both);
  ASSERT_EQ(plan.size(), 6u);
  const double f[6] = {36, 38, 40, 40, 38, 36};
  for (std::size_t k = 0; k < 6; ++k)
  {
    EXPECT_EQ(plan[k].frequency, f[k]);
    EXPECT_EQ(plan[k].branch, k < 3 ? 0u : 1u);
    EXPECT_EQ(plan[k].direction, k < 3 ? 1 : -1);
    EXPECT_EQ(plan[k].fresh_start, k == 0 || k == 3);
  }
}

// The units of work of a parallel sweep: every point in exactly one branch, in plan order.
TEST(SweepPlan, BranchesHoldEveryPointOnceInOrder)
{
  const auto fresh = points_by_branch(plan_sweep({30, 31, 32}, SweepMode::fresh));
  EXPECT_EQ(fresh, (std::vector<std::vector<std::size_t>>{{0}, {1}, {2}}));
  const auto up_down = points_by_branch(plan_sweep({30, 31, 32}, SweepMode::both));
  EXPECT_EQ(up_down, (std::vector<std::vector<std::size_t>>{{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(points_by_branch(plan_sweep({32, 30, 31}, SweepMode::down)), (std::vector<std::vector<std::size_t>>{{0, 1, 2}}));
}

TEST(SweepPlan, UnknownModeNamesTheParameter)
{
  try
  {
    (void)pdamp::parse_option<SweepMode>("sweep/mode", "sideways"); // parsed once, from its table
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("sweep/mode"), std::string::npos);
  }
}

// Fresh frequencies are run from every start (each its own branch); continuation points name
// the point they continue from.
TEST(SweepPlan, FreshFrequenciesRunFromEveryStartAndContinuationsNameTheirPredecessor)
{
  const auto fresh = plan_sweep({37.0, 38.0}, SweepMode::fresh, {PointStart::steady, PointStart::rest});
  ASSERT_EQ(fresh.size(), 4u);
  EXPECT_EQ(fresh[0].start, PointStart::steady);
  EXPECT_EQ(fresh[1].start, PointStart::rest);
  EXPECT_EQ(fresh[1].frequency, 37.0);
  EXPECT_EQ(fresh[3].branch, 3u);
  for (const auto& s : fresh)
    EXPECT_EQ(s.predecessor, -1);
  const auto up = plan_sweep({37.0, 38.0, 39.0}, SweepMode::up);
  EXPECT_EQ(up[0].predecessor, -1);
  EXPECT_EQ(up[1].predecessor, 0);
  EXPECT_EQ(up[2].predecessor, 1);
}
