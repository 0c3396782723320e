// Long studies (ctest -L long): the 512-sphere bed at 10 g for 1 s; 10^5 spheres stepping.
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::dem;
using pdamp::pi;

TEST(DemLong, NoneOf512EscapesAtTenGForOneSecond)
{
  // As DemCavityMotion.NoParticleEscapesAtTenG, 512 x 0.79 mm, 1 s (2e6 steps): centres stay
  // within the cavity less one radius plus 1 % of the radius.
  ShakeParameters sh;
  sh.amplitude = 10.0 * 9.81 / std::pow(2.0 * pi * 40.0, 2);
  ParticlesParameters pp;
  pp.count    = 512;
  pp.diameter = 0.79e-3;
  StepperSetup s;
  GranularStepper<OlsonLaw> st(random_fill(pp, s.material, s.inside_size), s);
  const Eigen::Vector3d half = 0.5 * s.inside_size;
  const double          R    = 0.5 * pp.diameter;
  double                worst = -1.0;
  while (st.time() < 1.01)
  {
    st.step(shake_motion(sh, st.time() + s.dt - 0.01));
    if (st.n_steps() % 100 == 0)
      for (const Eigen::Vector3d& x : st.particles().position_world)
      {
        const Eigen::Vector3d pc = st.cavity().to_cavity(x);
        for (int d = 0; d < 3; ++d)
          worst = std::max(worst, std::abs(pc[d]) - (half[d] - R));
      }
  }
  EXPECT_LT(worst, 0.01 * R);
}

TEST(DemLong, HundredThousandSpheres)
{
  // 10^5 spheres of 0.2 mm (20 % solid fraction) in a 10 x 10 x 10 mm box: builds and steps, and
  // the lists find the contacts (the brute-force check is in DemNeighbour for 2000 spheres).
  ParticlesParameters pp;
  pp.count    = 100000;
  pp.diameter = 0.2e-3;
  StepperSetup s;
  s.inside_size = Eigen::Vector3d::Constant(12e-3);
  s.options.reorder_on_rebuild = true;
  GranularStepper<OlsonLaw> st(random_fill(pp, s.material, s.inside_size), s);
  for (int k = 0; k < 2000; ++k)
    st.step(pdamp::CavityMotion{});
  EXPECT_EQ(st.particles().size(), 100000u);
  EXPECT_GT(st.n_touching_walls(), 0u);
}
