// Neighbour search: the cell grid finds exactly the brute-force candidate set, keys sorted, for
// 1 to 2000 particles; the lists are rebuilt in time.
#include "dem/contact_table.h"
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"
#include "dem/neighbour_grid.h"
#include "dem/shake.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace pdamp::dem;

TEST(DemNeighbour, GridEqualsBruteForce)
{
  std::mt19937_64 rng(42);
  for (const std::uint32_t n : {1u, 2u, 50u, 2000u})
  {
    const Eigen::Vector3d size(10e-3, 7e-3, 12e-3);
    const BoxCavity       cavity(size, pdamp::CavityMotion{});
    std::uniform_real_distribution<double> u(-0.5, 0.5), ur(0.1e-3, 0.4e-3);
    std::vector<Eigen::Vector3d> x(n);
    std::vector<double>          radius(n);
    std::vector<std::uint32_t>   id(n);
    for (std::uint32_t i = 0; i < n; ++i)
    {
      // Some particles slightly outside the cavity: they must still be found.
      x[i]      = Eigen::Vector3d(1.02 * u(rng) * size[0], 1.02 * u(rng) * size[1], 1.02 * u(rng) * size[2]);
      radius[i] = ur(rng);
      id[i]     = n - 1 - i; // ids not equal to indices
    }
    const double  skin = 0.05e-3;
    NeighbourGrid grid;
    grid.bin(x, radius, id, cavity, skin);
    std::vector<std::uint64_t> key, wkey;
    std::vector<std::uint32_t> first, second, wfirst, wsecond;
    grid.pairs(x, radius, id, key, first, second);
    grid.walls(x, radius, id, cavity, wkey, wfirst, wsecond);
    std::vector<std::uint64_t> brute, wbrute;
    for (std::uint32_t i = 0; i < n; ++i)
    {
      for (std::uint32_t j = i + 1; j < n; ++j)
      {
        const double cut = radius[i] + radius[j] + skin;
        if ((x[i] - x[j]).squaredNorm() < cut * cut)
          brute.push_back(pair_key(id[i], id[j]));
      }
      for (std::uint32_t w = 0; w < 6; ++w)
        if (cavity.distance(x[i], w) < radius[i] + skin)
          wbrute.push_back(wall_key(id[i], w));
    }
    std::sort(brute.begin(), brute.end());
    std::sort(wbrute.begin(), wbrute.end());
    EXPECT_EQ(key, brute) << n;
    EXPECT_EQ(wkey, wbrute) << n;
    for (std::size_t r = 0; r < key.size(); ++r)
      EXPECT_EQ(key[r], pair_key(id[first[r]], id[second[r]]));
  }
}

TEST(DemNeighbour, NoContactMissedBetweenRebuilds)
{
  // A fast sphere crossing a row of resting ones: every touching pair the brute force sees at any
  // step is in the stepper's table as touching (the skin/2 criterion keeps the lists complete).
  MaterialParameters m;
  m.friction = 0.0;
  StepperSetup s;
  s.material              = m;
  s.inside_size           = Eigen::Vector3d(30e-3, 4e-3, 4e-3);
  s.options.gravity_world = Eigen::Vector3d::Zero();
  Particles p;
  const double R = 0.5e-3;
  for (int k = 0; k < 10; ++k)
    p.add(Eigen::Vector3d(-10e-3 + 2.5e-3 * k, 0.0, 0.0), Eigen::Vector3d::Zero(), R, 7900.0);
  p.add(Eigen::Vector3d(-14e-3, 0.0, 0.0), Eigen::Vector3d(2.0, 0.0, 0.0), R, 7900.0);
  GranularStepper<OlsonLaw> st(p, s);
  std::size_t max_touch = 0;
  for (int k = 0; k < 40000; ++k)
  {
    st.step(pdamp::CavityMotion{});
    const Particles& q = st.particles();
    std::size_t brute = 0;
    for (std::uint32_t i = 0; i < q.size(); ++i)
      for (std::uint32_t j = i + 1; j < q.size(); ++j)
        brute += (q.position_world[i] - q.position_world[j]).norm() < q.radius[i] + q.radius[j];
    ASSERT_EQ(st.n_touching_pairs(), brute) << "step " << k;
    max_touch = std::max(max_touch, brute);
  }
  EXPECT_GT(max_touch, 0u);
  EXPECT_GT(st.n_rebuilds(), 5u);
}

TEST(DemNeighbour, ShakenGasListsStayComplete)
{
  // 64 spheres in the cavity shaken at 5 g (walls moving, skin 0.025 d, gap bins skipped while
  // they cannot touch): every brute-force contact, particle-particle and particle-wall, is found.
  ParticlesParameters pp;
  StepperSetup        s;
  GranularStepper<HertzMindlinLaw> st(random_fill(pp, s.material, s.inside_size), s);
  ShakeParameters sh;
  const Eigen::Vector3d half = 0.5 * s.inside_size;
  while (st.time() < 0.03)
  {
    st.step(shake_motion(sh, st.time() + s.dt - 0.005));
    if (st.n_steps() % 10 != 0)
      continue;
    const Particles& q = st.particles();
    std::size_t pairs = 0, walls = 0;
    for (std::uint32_t i = 0; i < q.size(); ++i)
    {
      for (std::uint32_t j = i + 1; j < q.size(); ++j)
        pairs += (q.position_world[i] - q.position_world[j]).norm() < q.radius[i] + q.radius[j];
      const Eigen::Vector3d pc = st.cavity().to_cavity(q.position_world[i]);
      for (int d = 0; d < 3; ++d)
        walls += (pc[d] + half[d] < q.radius[i]) + (half[d] - pc[d] < q.radius[i]);
    }
    ASSERT_EQ(st.n_touching_pairs(), pairs) << "step " << st.n_steps();
    ASSERT_EQ(st.n_touching_walls(), walls) << "step " << st.n_steps();
  }
  EXPECT_GT(st.n_rebuilds(), 10u);
}
