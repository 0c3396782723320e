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
  // The keyword is parsed once, from the structure models' one table (structure_model.h).
  EXPECT_THROW(pdamp::parse_option<StructureModel>("structure/model", "timoshenko"), std::invalid_argument);
}

TEST(FemParameters, UnknownMassMatrixRejected)
{
  // The keyword is parsed once, from the option's one table (parameters.h).
  EXPECT_THROW(pdamp::parse_option<MassMatrix>("beam/mass_matrix", "diagonal"), std::invalid_argument);
  EXPECT_EQ(pdamp::parse_option<MassMatrix>("beam/mass_matrix", "lumped"), MassMatrix::lumped);
  EXPECT_EQ(pdamp::option_keywords<SolidModeSelection>("|"), "first|vertical-bending");
  BeamParameters b;
  b.mass_matrix = MassMatrix::lumped;
  EXPECT_NO_THROW(b.validate());
}
