// Module-level checks that validate() rejects what the parameter file's patterns cannot see.
#include "dem/parameters.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace pdamp::dem;

TEST(DemParameters, DefaultsArePaperScene)
{
  EXPECT_NO_THROW(ParticlesParameters{}.validate());
  EXPECT_NO_THROW(MaterialParameters{}.validate());
  EXPECT_NO_THROW(ImpactParameters{}.validate());
  EXPECT_NO_THROW(ShakeParameters{}.validate());
}

TEST(DemParameters, RejectionNamesEntryAndValue)
{
  MaterialParameters m;
  m.contact_law = "dashpot";
  try
  {
    m.validate();
    FAIL() << "unknown contact law accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()), "material/contact_law = dashpot: must be olson or hertz-mindlin");
  }
}

TEST(DemParameters, WindowLongerThanDurationRejected)
{
  ShakeParameters s;
  s.window = 2.0 * s.duration;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

TEST(DemParameters, WallStiffnessIsRigidOrPair)
{
  MaterialParameters m;
  EXPECT_EQ(m.wall_stiffness, "rigid");
  m.wall_stiffness = "pair";
  EXPECT_NO_THROW(m.validate());
  m.wall_stiffness = "soft";
  EXPECT_THROW(m.validate(), std::invalid_argument);
}
