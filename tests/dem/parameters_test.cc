// Module-level checks that validate() rejects what the parameter file's patterns cannot see.
#include "dem/contact_law_registry.h"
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

TEST(DemParameters, KeywordOptionsParseFromTheirTable)
{
  // Each option's keywords are spelled once (parameters.h); parse, spelling and the refusal of
  // an unknown keyword all come from that table.
  MaterialParameters m;
  EXPECT_EQ(m.wall_stiffness, WallStiffness::rigid);
  EXPECT_EQ(pdamp::parse_option<WallStiffness>("material/wall_stiffness", "pair"), WallStiffness::pair);
  EXPECT_STREQ(pdamp::option_keyword(ShakeForm::one_minus_cos), "one-minus-cos");
  EXPECT_EQ(pdamp::option_keywords<OlsonIncrement>("|"), "midpoint|exact");
  try
  {
    pdamp::parse_option<WallStiffness>("material/wall_stiffness", "soft");
    FAIL() << "unknown wall stiffness accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()), "material/wall_stiffness = soft: must be one of rigid, pair");
  }
}

TEST(DemParameters, ContactLawNamesComeFromTheRegistry)
{
  // validate() accepts exactly the registry's names; the pattern is built from the same list.
  std::string pattern;
  for (const ContactLawEntry& e : contact_law_registry())
  {
    MaterialParameters m;
    m.contact_law = e.name;
    EXPECT_NO_THROW(m.validate()) << e.name;
    pattern += (pattern.empty() ? "" : "|") + std::string(e.name);
  }
  EXPECT_EQ(contact_law_keywords("|"), pattern);
  EXPECT_EQ(contact_law_keywords("|"), "olson|hertz-mindlin");
  EXPECT_NE(contact_law_help().find("hertz-mindlin: "), std::string::npos);
}
