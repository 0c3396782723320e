#include "coupling/parameters.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pdamp::coupling;

TEST(SweepParameters, RangeIncludesStop)
{
  SweepParameters s;
  s.frequencies = "30:46:0.5";
  const auto f  = s.frequency_list();
  ASSERT_EQ(f.size(), 33u);
  EXPECT_DOUBLE_EQ(f.front(), 30.0);
  EXPECT_NEAR(f.back(), 46.0, 1e-12); // absolute: k*step in double, exact to rounding
}

TEST(SweepParameters, RangeNeverPassesStop)
{
  // A stop off the grid ends the range at the last point below it: 30:46.6:1 is 30..46, not
  // 47 (which rounding to the nearest count gave). A stop on the grid up to rounding stays in:
  // (37.6 - 37.3) / 0.025 is 11.99999999999997 in double.
  SweepParameters s;
  s.frequencies = "30:46.6:1";
  auto f        = s.frequency_list();
  ASSERT_EQ(f.size(), 17u);
  EXPECT_DOUBLE_EQ(f.back(), 46.0);
  s.frequencies = "37.3:37.6:0.025";
  f             = s.frequency_list();
  ASSERT_EQ(f.size(), 13u);
  EXPECT_NEAR(f.back(), 37.6, 1e-12); // absolute: k*step in double, exact to rounding
}

TEST(SweepParameters, ListParsed)
{
  SweepParameters s;
  s.frequencies = "36, 37.5,39";
  EXPECT_EQ(s.frequency_list(), (std::vector<double>{36.0, 37.5, 39.0}));
}

TEST(SweepParameters, RangesAndFrequenciesMix)
{
  SweepParameters s;
  s.frequencies = "34:35:0.5, 37.9:38:0.05,40";
  const auto f  = s.frequency_list();
  ASSERT_EQ(f.size(), 7u);
  const double expected[7] = {34.0, 34.5, 35.0, 37.9, 37.95, 38.0, 40.0};
  for (std::size_t k = 0; k < 7; ++k)
    EXPECT_NEAR(f[k], expected[k], 1e-12) << k; // k*step in double, exact to rounding
}

TEST(SweepParameters, MalformedListsRejected)
{
  for (const char* bad : {"", "36,,37", "36:30:1", "30:40", "30:40:0", "abc", "36,-1", "1:2:3:4", "30:31:1,,32", "30:31:-1"})
  {
    SweepParameters s;
    s.frequencies = bad;
    EXPECT_THROW(s.validate(), std::invalid_argument) << bad;
  }
}

TEST(DriveParameters, ForceLevelNeedsForce)
{
  DriveParameters d;
  d.level = "force";
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d.force = 0.1;
  EXPECT_NO_THROW(d.validate());
}
