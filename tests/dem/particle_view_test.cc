// The copy-free view of a stepper's particles holds exactly what particles() copies, full-step
// velocities included, before the first step and across rebuilds that reorder the particles.
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"

#include <gtest/gtest.h>

#include <vector>

using namespace pdamp::dem;

namespace
{
  // Exact equality: both are formed by the same arithmetic from the same state.
  void expect_same(const ParticleView& v, const Particles& q)
  {
    ASSERT_EQ(v.size(), q.size());
    for (std::uint32_t i = 0; i < q.size(); ++i)
    {
      EXPECT_EQ(v.position_world[i], q.position_world[i]) << i;
      EXPECT_EQ(v.velocity_world()[i], q.velocity_world[i]) << i;
      EXPECT_EQ(v.omega_world()[i], q.omega_world[i]) << i;
      EXPECT_EQ(v.velocity(i), q.velocity_world[i]) << i;
      EXPECT_EQ(v.omega(i), q.omega_world[i]) << i;
      EXPECT_EQ(v.force_world[i], q.force_world[i]) << i;
      EXPECT_EQ(v.torque_world[i], q.torque_world[i]) << i;
      EXPECT_EQ(v.radius[i], q.radius[i]) << i;
      EXPECT_EQ(v.inv_mass[i], q.inv_mass[i]) << i;
      EXPECT_EQ(v.inv_inertia[i], q.inv_inertia[i]) << i;
      EXPECT_EQ(v.id[i], q.id[i]) << i;
      EXPECT_EQ(v.mass(i), q.mass(i)) << i;
    }
  }
} // namespace

TEST(DemParticleView, EqualsParticlesAcrossReorderingRebuilds)
{
  // 40 spheres falling into a small box, reordered by cell at every rebuild.
  MaterialParameters m;
  m.contact_law = "hertz-mindlin";
  ParticlesParameters pp;
  pp.count    = 40;
  pp.diameter = 1.59e-3;
  pp.seed     = 3;
  StepperSetup s;
  s.material                   = m;
  s.inside_size                = Eigen::Vector3d(6e-3, 6e-3, 12e-3);
  s.options.reorder_on_rebuild = true;
  GranularStepper<HertzMindlinLaw> st(random_fill(pp, m, s.inside_size), s);
  expect_same(st.view(), st.particles()); // before the first step: velocities as stored
  std::vector<std::uint32_t> previous_ids = st.view().id;
  int                        n_reordered  = 0;
  for (int k = 1; k <= 40000; ++k)
  {
    st.step(pdamp::CavityMotion{});
    if (k % 50 == 0)
    {
      // The view first (its velocities are formed on demand), then the copy, then the view again.
      const ParticleView v = st.view();
      const std::vector<Eigen::Vector3d> v_first = v.velocity_world();
      expect_same(v, st.particles());
      EXPECT_EQ(v_first, st.view().velocity_world());
      n_reordered += st.view().id != previous_ids;
      previous_ids = st.view().id;
    }
  }
  // The check must have seen the arrays permuted between two looks, several times.
  EXPECT_GT(n_reordered, 2);
  EXPECT_GT(st.n_rebuilds(), 10u);
}
