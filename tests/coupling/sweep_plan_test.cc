// The sweep's points, branches and their distribution over ranks (coupling/sweep_plan.h).
#include "coupling/sweep_plan.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pdamp::coupling;

TEST(SweepPlan, FreshPointsAreIndependentBranches)
{
  const auto plan = plan_sweep({38.0, 36.0, 40.0}, "fresh");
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
  const auto plan = plan_sweep({38.0, 36.0, 40.0}, "both");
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

TEST(SweepPlan, RanksShareWholeBranchesAndEveryPointOnce)
{
  const auto plan = plan_sweep({30, 31, 32, 33, 34}, "fresh");
  std::vector<int> seen(plan.size(), 0);
  for (unsigned int r = 0; r < 2; ++r)
    for (const auto k : points_of_rank(plan, r, 2))
    {
      ++seen[k];
      EXPECT_EQ(plan[k].branch % 2, r);
    }
  for (const int s : seen)
    EXPECT_EQ(s, 1);
  const auto up_down = plan_sweep({30, 31, 32}, "both");
  EXPECT_EQ(points_of_rank(up_down, 0, 2), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(points_of_rank(up_down, 1, 2), (std::vector<std::size_t>{3, 4, 5}));
  EXPECT_EQ(points_of_rank(up_down, 0, 1).size(), 6u);
}

TEST(SweepPlan, UnknownModeNamesTheParameter)
{
  try
  {
    (void)plan_sweep({30}, "sideways");
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("sweep/mode"), std::string::npos);
  }
}
