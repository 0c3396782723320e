#include "fem/parameters.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pdamp::fem;

TEST(FemParameters, DefaultsValidate)
{
  EXPECT_NO_THROW(BeamParameters{}.validate());
  EXPECT_NO_THROW(CavityParameters{}.validate());
  EXPECT_NO_THROW(StructureParameters{}.validate());
  EXPECT_NO_THROW(SolidParameters{}.validate());
}

TEST(FemParameters, UnknownModelRejected)
{
  StructureParameters s;
  s.model = "timoshenko";
  EXPECT_THROW(s.validate(), std::invalid_argument);
}
