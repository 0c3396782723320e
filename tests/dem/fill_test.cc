// Initial fills: random placement and the peers' LAMMPS data-file format; settling.
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"
#include "dem/contact_law_registry.h"
#include "dem/settle.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace pdamp::dem;
using pdamp::pi;

TEST(DemFill, RandomFillIsNonOverlappingInsideAndSeeded)
{
  ParticlesParameters pp; // 64 x 1.59 mm
  const MaterialParameters m;
  const Eigen::Vector3d    size(6.68e-3, 9.45e-3, 9.45e-3);
  const Particles a = random_fill(pp, m, size), b = random_fill(pp, m, size);
  pp.seed           = 2;
  const Particles c = random_fill(pp, m, size);
  ASSERT_EQ(a.size(), 64u);
  for (std::uint32_t i = 0; i < a.size(); ++i)
  {
    for (int d = 0; d < 3; ++d)
      EXPECT_LE(std::abs(a.position_world[i][d]), 0.5 * size[d] - a.radius[i]);
    for (std::uint32_t j = i + 1; j < a.size(); ++j)
      EXPECT_GE((a.position_world[i] - a.position_world[j]).norm(), 2.0 * a.radius[i]);
    EXPECT_EQ(a.position_world[i], b.position_world[i]); // same seed, same fill
  }
  EXPECT_NE(a.position_world[0], c.position_world[0]);
  pp.count = 100000;
  EXPECT_THROW(random_fill(pp, m, size), std::invalid_argument);
}

// Where random addition jams, the spheres go on a lattice: 8 spheres of 3.175 mm (the paper's
// fill mass as 8) fit 2 x 2 x 2 in the paper's cavity but jam at random; 968 of 0.79 mm fill
// its 8 x 11 x 11 lattice, 969 do not fit; 2 of 5.04 mm (the paper's fill mass halved), for
// which the lattice has one point, go on opposite corners of the centres' box (6.45 mm apart).
// Inside, not overlapping, and seeded as before; 3 of 5.04 mm do not fit.
TEST(DemFill, AFillThatJamsAtRandomGoesOnALattice)
{
  ParticlesParameters      pp;
  const MaterialParameters m;
  const Eigen::Vector3d    size(6.68e-3, 9.45e-3, 9.45e-3);
  for (const auto& [count, diameter] : std::vector<std::pair<unsigned int, double>>{{8, 3.175e-3}, {968, 0.79e-3}, {2, 5.04e-3}})
  {
    pp.count           = count;
    pp.diameter        = diameter;
    const Particles a  = random_fill(pp, m, size);
    ASSERT_EQ(a.size(), count);
    for (std::uint32_t i = 0; i < a.size(); ++i)
    {
      for (int d = 0; d < 3; ++d)
        EXPECT_LE(std::abs(a.position_world[i][d]), 0.5 * size[d] - a.radius[i]) << count << " " << i;
      for (std::uint32_t j = i + 1; j < a.size(); ++j)
        EXPECT_GE((a.position_world[i] - a.position_world[j]).norm(), 2.0 * a.radius[i] * (1.0 - 1e-12));
    }
    EXPECT_EQ(random_fill(pp, m, size).position_world[0], a.position_world[0]) << "seeded";
  }
  pp.count = 969;
  EXPECT_THROW(random_fill(pp, m, size), std::invalid_argument);
  pp.count    = 3;
  pp.diameter = 5.04e-3;
  EXPECT_THROW(random_fill(pp, m, size), std::invalid_argument);
}

TEST(DemFill, ReadsLammpsDataFile)
{
  // The format of the peers' data.fill* files (atom_style sphere: id type diameter density x y z).
  std::istringstream in(R"(Olson damper fill 3 test

3 atoms
1 atom types

-5.000000e-04 9.950000e-03 xlo xhi
-5.000000e-04 7.180000e-03 ylo yhi
-5.000000e-04 1.150306e-02 zlo zhi

Atoms # sphere

2 1 1.590000e-03 7900.0 3.0e-03 8.0e-04 9.0e-04
1 1 1.590000e-03 7900.0 1.0e-03 8.0e-04 8.0e-04

3 1 1.590000e-03 7900.0 5.0e-03 2.0e-03 8.0e-04
)");
  const LammpsData d = read_lammps_data(in);
  ASSERT_EQ(d.atoms.size(), 3u);
  EXPECT_EQ(d.atoms[0].id, 1u); // sorted by id
  EXPECT_DOUBLE_EQ(d.lo.y(), -5e-4);
  EXPECT_DOUBLE_EQ(d.hi.z(), 1.150306e-02);
  EXPECT_DOUBLE_EQ(d.atoms[1].position.z(), 9e-4);
  // Peers' box: 9.45 x 6.68 x 9.45 mm with its corner at the origin; swap x and y for the paper's
  // cavity.
  const Eigen::Vector3d centre(4.725e-3, 3.34e-3, 4.725e-3);
  const Particles       p = particles_from_lammps(d, centre, true);
  EXPECT_DOUBLE_EQ(p.radius[0], 0.795e-3);
  EXPECT_NEAR(p.position_world[0].x(), 8e-4 - 3.34e-3, 1e-18);
  EXPECT_NEAR(p.position_world[0].y(), 1e-3 - 4.725e-3, 1e-18);
  EXPECT_NEAR(p.mass(0), 7900.0 * 4.0 / 3.0 * pi * std::pow(0.795e-3, 3), 1e-20);

  std::istringstream bad("title\n\n2 atoms\n\nAtoms\n\n1 1 1e-3 7900 0 0 0\n");
  EXPECT_THROW(read_lammps_data(bad), std::runtime_error);
}

TEST(DemFill, RandomFillSettlesUnderGravity)
{
  // 64 spheres dropped in the paper's cavity come to rest on the floor within 0.3 s: kinetic
  // energy below 1e-6 of the potential energy they lost (measured 2.5e-8; eq. 13 has no static
  // friction, so a residual sliding chatter stays), everything in the lower half.
  ParticlesParameters pp;
  StepperSetup        s;
  auto st = make_stepper(random_fill(pp, s.material, s.inside_size), s);
  const double pe0 = st->ledger().gravitational;
  SettleOptions so;
  so.duration          = 0.3;
  const SettleResult r = settle(*st, so);
  EXPECT_NEAR(r.time_s, 0.3, 0.5 * s.dt);
  EXPECT_EQ(r.steps, 600000u);
  const EnergyLedger L = st->ledger();
  EXPECT_LT(r.kinetic_j, 1e-6 * (pe0 - L.gravitational));
  for (const Eigen::Vector3d& x : st->particles().position_world)
    EXPECT_LT(x.z(), 0.0);
}
