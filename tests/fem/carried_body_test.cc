// A rigid body carried at the cavity centre through the attachment (fem/carried_body.h): the
// rigid fill of `particles/model = rigid`, on the empty structure's own unknowns.
#include "core/constants.h"
#include "fem/carried_body.h"
#include "fem/structure_factory.h"
#include "fem/tip_body.h"

#include <gtest/gtest.h>

#include <string>

using namespace pdamp::fem;

namespace
{
  StructureInputs scene(const std::string& model, const double added_mass, const unsigned int modes = 4)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<StructureModel>("structure/model", model);
    c.structure.modes = modes;
    c.beam.elements   = 10;
    c.added_mass      = added_mass;
    return c;
  }

  // The paper's 64 x 1.59 mm steel fill [kg].
  const double fill_mass = 64 * 7900.0 * pdamp::pi / 6.0 * 1.59e-3 * 1.59e-3 * 1.59e-3;
} // namespace

// The lumped model carries a mass on its one coordinate, the cavity's z: m_eq + m with the empty
// beam's k_eq, c and drive, which is what a DEM fill resting on the floor adds (its force -m a_z
// on that coordinate). Exact but for the one addition's rounding.
TEST(CarriedBody, TheLumpedModelAddsTheMassToItsCoordinate)
{
  const LinearSystem empty  = build_system(scene("lumped", 0.0));
  const LinearSystem loaded = build_system(scene("lumped", fill_mass));
  EXPECT_NEAR(loaded.mass(0, 0), empty.mass(0, 0) + fill_mass, 1e-15 * loaded.mass(0, 0));
  EXPECT_EQ(loaded.stiffness(0, 0), empty.stiffness(0, 0));
  EXPECT_EQ(loaded.damping(0, 0), empty.damping(0, 0));
  EXPECT_EQ(loaded.drive(0), empty.drive(0));
  EXPECT_EQ(loaded.attachment, empty.attachment);
}

// On eb-modal the body is added to the empty beam's modes, so K = 4 keeps the empty modes' drive
// and damping exactly (what a DEM point steps), and its mass matrix is I + Phi^T A^T D A: with the
// attachment of the kept modes, the carried body's kinetic energy at a unit cavity translation z
// is m/2, and at a unit rotation about y it is m (j_y + e^2)/2 with the tip body's lever.
TEST(CarriedBody, TheModalModelKeepsTheEmptyModesAndAddsTheBody)
{
  const LinearSystem empty  = build_system(scene("eb-modal", 0.0));
  const LinearSystem loaded = build_system(scene("eb-modal", fill_mass));
  EXPECT_EQ(loaded.stiffness, empty.stiffness);
  EXPECT_EQ(loaded.damping, empty.damping);
  EXPECT_EQ(loaded.drive, empty.drive);
  const Eigen::MatrixXd added = loaded.mass - empty.mass;
  // A q with q = A^+ (a unit motion of the centre) reproduces the body's energy through A only.
  const Eigen::MatrixXd a = empty.attachment;
  const Eigen::Vector3d j = box_inertia_per_mass(CavityParameters{});
  for (const int row : {2, 4})
  {
    const Eigen::VectorXd q = a.row(row).transpose() / a.row(row).squaredNorm();
    const Eigen::Matrix<double, 6, 1> c = a * q; // the centre's motion for q (z and rotation couple)
    const double expected = fill_mass * (c.head<3>().squaredNorm() + c.tail<3>().cwiseProduct(c.tail<3>()).dot(j));
    EXPECT_NEAR(q.dot(added * q), expected, 1e-12 * expected) << "row " << row;
  }
}

// The tip body's rotary inertia (fem/tip_body.h) and the carried body's about y are one box, so
// eb (the tip body) and eb-modal with every mode (the carried body) are one model; the
// receptance check of that is FemSteadyStart.AddedMassKeepsTheEmptyCavityDamping.
TEST(CarriedBody, TheTipBodyAndTheCarriedBodyAreOneBox)
{
  const BeamParameters   beam;
  const CavityParameters cavity;
  const TipBody          body = cavity_tip_body(beam, cavity, fill_mass);
  EXPECT_DOUBLE_EQ(body.rotary_inertia, body.mass * box_inertia_per_mass(cavity).y());
  EXPECT_DOUBLE_EQ(box_inertia_per_mass(cavity).y(),
                   (cavity.length * cavity.length + cavity.height * cavity.height) / 12.0);
}
