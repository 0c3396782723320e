// Starting a driven point with a settled fill: the fill carried rigidly to the cavity's new
// state (DemStepper::carry_with_cavity), a thrown fill (DemStepper::throw_fill), and copies of a
// settled bed (DemStepper::clone).
#include "dem/contact_law_registry.h"
#include "dem/initial_fill.h"
#include "dem/settle.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::dem;

namespace
{
  std::unique_ptr<DemStepper> settled_bed(const unsigned int count, const double diameter)
  {
    ParticlesParameters pp;
    pp.count    = count;
    pp.diameter = diameter;
    StepperSetup setup;
    auto         s = make_stepper(random_fill(pp, setup.material, setup.inside_size), setup);
    SettleOptions o;
    o.duration = 0.02;
    settle(*s, o);
    return s;
  }

  pdamp::CavityMotion moving_pose()
  {
    pdamp::CavityMotion m;
    m.position_world         = Eigen::Vector3d(0.3, 0.0, -1.2e-4);
    m.rotation_world         = Eigen::AngleAxisd(1.5e-3, Eigen::Vector3d::UnitY()).toRotationMatrix();
    m.velocity_world         = Eigen::Vector3d(0.0, 0.0, 0.045);
    m.angular_velocity_world = Eigen::Vector3d(0.0, -0.3, 0.0);
    return m;
  }
} // namespace

// Carried to a moving, tilted pose, every sphere keeps its position and velocity relative to
// the cavity (rounding: 1e-15 m, 1e-12 m/s, and gravity's part below), takes the cavity's rigid velocity, the touching
// contacts stay the same (overlaps unchanged), and the ledger's residual is unchanged to
// rounding of the energies (1e-12 of the kinetic energy added).
TEST(DemCarry, FillKeepsItsStateRelativeToTheCavity)
{
  const auto                s      = settled_bed(64, 1.59e-3);
  const pdamp::CavityMotion from   = s->cavity().motion();
  const auto                before = s->particles();
  const std::size_t         pairs = s->n_touching_pairs(), walls = s->n_touching_walls();
  const double              residual = s->ledger().residual();
  const pdamp::CavityMotion to       = moving_pose();
  s->carry_with_cavity(to);
  const auto& after = s->particles();
  ASSERT_EQ(after.size(), before.size());
  // Full-step velocities add the half kick dt/2 (F/m + g) to the stored half-step ones: F turns
  // with the cavity, gravity does not, so the relative full-step velocity differs from the
  // turned one by dt/2 g theta (theta = 1.5e-3 rad here: 3.7e-9 m/s), physically right.
  const double gravity_kick_turned = 1.01 * 0.5 * s->dt() * 9.81 * 1.5e-3;
  double       kinetic             = 0.0;
  for (std::uint32_t k = 0; k < after.size(); ++k)
  {
    std::uint32_t i = 0; // the same sphere (a rebuild may reorder)
    while (before.id[i] != after.id[k])
      ++i;
    const Eigen::Vector3d r_before = from.rotation_world.transpose() * (before.position_world[i] - from.position_world);
    const Eigen::Vector3d r_after  = to.rotation_world.transpose() * (after.position_world[k] - to.position_world);
    EXPECT_LT((r_after - r_before).norm(), 1e-15);
    const Eigen::Vector3d rigid = to.velocity_world + to.angular_velocity_world.cross(after.position_world[k] - to.position_world);
    const Eigen::Vector3d rel_after  = to.rotation_world.transpose() * (after.velocity_world[k] - rigid);
    const Eigen::Vector3d rel_before = from.rotation_world.transpose() * before.velocity_world[i];
    EXPECT_LT((rel_after - rel_before).norm(), 1e-12 + gravity_kick_turned);
    kinetic += 0.5 * after.mass(k) * after.velocity_world[k].squaredNorm();
  }
  EXPECT_EQ(s->n_touching_pairs(), pairs);
  EXPECT_EQ(s->n_touching_walls(), walls);
  EXPECT_NEAR(s->ledger().residual(), residual, 1e-12 * kinetic);
}

// A thrown fill (DemStepper::throw_fill): every sphere's velocity gains the throw (its
// full-step velocity too, to rounding), positions stay, and the ledger's residual is unchanged
// to rounding of the kinetic energy the throw adds (1e-12 of it).
TEST(DemCarry, ThrowAddsOneVelocityAndKeepsTheLedgerClosed)
{
  const auto            s        = settled_bed(64, 1.59e-3);
  const auto            before   = s->particles();
  const double          residual = s->ledger().residual();
  const Eigen::Vector3d v(0.0, 0.0, 0.15);
  s->throw_fill(v);
  const auto& after   = s->particles();
  double      kinetic = 0.0;
  for (std::uint32_t k = 0; k < after.size(); ++k)
  {
    std::uint32_t i = 0; // the same sphere (a rebuild may reorder)
    while (before.id[i] != after.id[k])
      ++i;
    EXPECT_EQ(after.position_world[k], before.position_world[i]);
    EXPECT_LT((after.velocity_world[k] - before.velocity_world[i] - v).norm(), 1e-12);
    kinetic += 0.5 * after.mass(k) * after.velocity_world[k].squaredNorm();
  }
  EXPECT_NEAR(s->ledger().residual(), residual, 1e-12 * kinetic);
}

// A copy of a settled bed is the same bed: stepped alike, original and copy give the same
// bits, and stepping the copy leaves the original untouched.
TEST(DemCarry, CloneIsAnIndependentCopy)
{
  const auto                s    = settled_bed(64, 1.59e-3);
  const auto                copy = s->clone();
  const pdamp::CavityMotion rest = s->cavity().motion();
  const Eigen::Vector3d     x0   = s->particles().position_world[5];
  for (int k = 0; k < 2000; ++k)
    copy->step(rest);
  EXPECT_EQ(s->particles().position_world[5], x0);
  for (int k = 0; k < 2000; ++k)
    s->step(rest);
  for (std::uint32_t i = 0; i < s->particles().size(); ++i)
    EXPECT_EQ(s->particles().position_world[i], copy->particles().position_world[i]) << i;
  EXPECT_EQ(s->ledger().dissipated_normal, copy->ledger().dissipated_normal);
}
