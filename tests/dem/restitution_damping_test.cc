// hertz-mindlin's two dampings (material/damping, dem/hertz_tsuji_normal.h): Tsuji's fit does
// not rebound at its input (0.8 gives 0.853, as LAMMPS' `damping tsuji` does), the restitution
// damping does, at every speed and size, against a wall and a sphere.
#include "dem/hertz_tsuji_normal.h"
#include "dem/impact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::dem;

TEST(RestitutionDamping, TheDimensionlessImpactIsElasticWithoutDampingAndTsujisFitMissesItsInput)
{
  // RK4 at 1e-4 of the unit Hertz time conserves the elastic impact's energy to 1e-9.
  EXPECT_NEAR(restitution_of_alpha(0.0), 1.0, 1e-6);
  // Tsuji's alpha(0.8) = 0.1127 rebounds at 0.853 (the value `pdamp impact` measures with
  // hertz-mindlin, and LAMMPS' damping tsuji): 6.6 % above its input.
  EXPECT_NEAR(restitution_of_alpha(tsuji_alpha(0.8)), 0.853, 2e-3);
}

TEST(RestitutionDamping, TheSolvedAlphaReboundsAtItsInput)
{
  for (const double e : {0.3, 0.5, 0.8, 0.95, 1.0})
  {
    EXPECT_NEAR(restitution_of_alpha(restitution_alpha(e)), e, 1e-9) << e;
  }
  // Falling with alpha, so that the bisection is sound.
  EXPECT_GT(restitution_of_alpha(0.1), restitution_of_alpha(0.2));
  EXPECT_THROW((void)restitution_alpha(0.0), std::invalid_argument);
  EXPECT_THROW((void)restitution_alpha(1.5), std::invalid_argument);
}

TEST(RestitutionDamping, DemImpactsReboundAtTheInputAtThreeSpeedsAndSizes)
{
  // Frictionless head-on impacts, 200 steps per elastic contact time: the DEM's own step error
  // is 1e-5 there (dem/README.md, impacts measured), so 1e-3 is the restitution's.
  MaterialParameters m;
  m.contact_law = "hertz-mindlin";
  m.friction    = 0.0;
  m.restitution = 0.8;
  m.damping     = NormalDamping::restitution;
  for (const ImpactTarget target : {ImpactTarget::wall, ImpactTarget::sphere})
    for (const double d : {0.79e-3, 1.59e-3, 6.35e-3})
      for (const double v : {0.05, 0.2, 1.0})
      {
        ImpactParameters impact;
        impact.target           = target;
        impact.speed            = v;
        const double      t_c   = run_impact(impact, m, d, 1e-9).collision_time_s;
        const ImpactResult r    = run_impact(impact, m, d, t_c / 200.0);
        EXPECT_NEAR(r.restitution, 0.8, 1e-3) << pdamp::option_keyword(target) << " d = " << d << " v = " << v;
      }
  // Tsuji's fit in the same impact: 0.853 at every speed.
  m.damping = NormalDamping::tsuji;
  ImpactParameters impact;
  impact.speed     = 0.2;
  const double t_c = run_impact(impact, m, 1.59e-3, 1e-9).collision_time_s;
  EXPECT_NEAR(run_impact(impact, m, 1.59e-3, t_c / 200.0).restitution, 0.853, 2e-3);
}
