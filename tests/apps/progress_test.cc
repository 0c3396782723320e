// Progress lines: durations as a person reads them; silence when quiet or when a log run is short.
#include "apps/session/progress.h"

#include <gtest/gtest.h>

#include <cmath>

using pdamp::format_duration;

TEST(Progress, DurationsReadable)
{
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(59.4), "59s");
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(3720.0), "1h02m");
  EXPECT_EQ(format_duration(NAN), "?") << "ETA before any progress is unknown, not a number";
  EXPECT_EQ(format_duration(-1.0), "?");
}

TEST(Progress, QuietPrintsNothing)
{
  ::testing::internal::CaptureStderr();
  {
    pdamp::Progress progress("quiet run", true);
    for (int i = 0; i <= 100; ++i)
      progress.update(i / 100.0);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, ShortRunOnALogIsSilent)
{
  // Under ctest stderr is a pipe, not a terminal: lines come every 30 s, so a short run prints none.
  ::testing::internal::CaptureStderr();
  {
    pdamp::Progress progress("short run", false);
    progress.update(0.5);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}
