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

TEST(FemParameters, UnknownMassMatrixRejected)
{
  BeamParameters b;
  b.mass_matrix = "diagonal";
  EXPECT_THROW(b.validate(), std::invalid_argument);
  b.mass_matrix = "lumped";
  EXPECT_NO_THROW(b.validate());
}
