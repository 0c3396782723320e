// The fastest-impact bound (dem/impact_bound.h): its closed forms, the law's restitution it is
// built from, and bouncing runs in which no contact closes faster than it. The scenes pump: a
// sphere near e = 0.91 shaken at 5 g gains speed from the walls, and the bound that left
// restitution out (2 v_c + sqrt(2 g gap), 0.78 m/s here) is passed by half again.
#include "dem/impact.h"
#include "dem/impact_bound.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace pdamp::dem;

namespace
{
  constexpr double pi = 3.14159265358979323846;

  /// Olson's law, 1.59 mm spheres, the paper's cavity shaken at `gamma` g and f Hz for `seconds`
  /// after settling; the bound of that motion and the run's fastest closings.
  struct Bounced
  {
    ImpactSpeeds  bound;
    ClosingSpeeds closing;
    double        old_bound; // 2 v_c + sqrt(2 g gap)
  };

  Bounced bounce(const unsigned int n, const double diameter, const double gamma, const double f, const double seconds)
  {
    ShakeSetup s;
    s.shake.frequency = f;
    s.shake.amplitude = gamma * 9.81 / std::pow(2.0 * pi * f, 2);
    s.shake.duration  = seconds;
    s.shake.window    = seconds;
    s.stepper.dt      = 0.5e-6; // the paper's step: 26 steps or more per contact at these bounds
    s.settle_s        = 0.02;
    ParticlesParameters fill;
    fill.count    = n;
    fill.diameter = diameter;
    const Particles p = random_fill(fill, s.stepper.material, s.stepper.inside_size);
    const double omega = 2.0 * pi * f, gap = s.stepper.inside_size.z() - diameter;
    Bounced b;
    b.bound     = largest_impact_speeds({omega * s.shake.amplitude, s.shake.amplitude, omega}, gap, 9.81,
                                        WallRestitution(s.stepper.material, {diameter}));
    b.closing   = run_shake(s, p).largest_closing;
    b.old_bound = 2.0 * omega * s.shake.amplitude + std::sqrt(2.0 * 9.81 * gap);
    return b;
  }
} // namespace

TEST(ImpactBound, ClosedFormsOfAConstantRestitution)
{
  // No gravity and walls that reverse within any crossing (omega large): the ground-frame pumping
  // bound, a sphere leaving at (1 + e)/(1 - e) v_c, wall contacts at that plus v_c = 2 v_c / (1 - e),
  // pairs at twice the sphere's. Bisected to 1e-10 of the speed; the restitution curve's floor at
  // 1 mm/s does not reach these speeds.
  const WallRestitution e(0.9);
  const ImpactSpeeds    s = largest_impact_speeds({0.1, 0.0, 1e6}, 1e-3, 0.0, e);
  EXPECT_NEAR(s.wall, 2.0 * 0.1 / 0.1, 1e-8);
  EXPECT_NEAR(s.pair, 2.0 * 1.9 / 0.1 * 0.1, 1e-8);
  // A cavity at rest: the free fall over the gap, sqrt(2 g gap), and twice that for pairs.
  const ImpactSpeeds rest = largest_impact_speeds({0.0, 0.0, 1.0}, 5e-3, 9.81, e);
  EXPECT_NEAR(rest.wall, std::sqrt(2.0 * 9.81 * 5e-3), 1e-8);
  EXPECT_NEAR(rest.pair, 2.0 * rest.wall, 1e-8);
  // Faster walls, faster impacts; a restitution that pumps past the measured 30 m/s has no bound.
  const ImpactSpeeds faster = largest_impact_speeds({0.2, 0.0, 1e6}, 1e-3, 0.0, e);
  EXPECT_GT(faster.wall, s.wall);
  EXPECT_TRUE(std::isinf(largest_impact_speeds({0.2, 0.0, 1e6}, 1e-3, 0.0, WallRestitution(0.995)).wall));
  EXPECT_THROW(largest_impact_speeds({-1.0, 0.0, 1.0}, 1e-3, 9.81, e), std::invalid_argument);
  EXPECT_THROW(largest_impact_speeds({0.1, 0.0, 1.0}, NAN, 9.81, e), std::invalid_argument);
  EXPECT_THROW(WallRestitution(1.0), std::invalid_argument);
}

TEST(ImpactBound, TheRestitutionIsTheLawsOwnAtAFineStep)
{
  // The curve's samples are fine-step wall impacts (t_c / 100); between them e is linear in
  // log v. Against an impact at t_c / 1000 at a speed between samples: within 2e-3 (the
  // measuring step's error is ~1e-3 of 1 - e^2, chart (a); the interpolation's over a 1.47x cell
  // of e's gentle rise with v, 0.905-0.925 over three decades, is below that).
  MaterialParameters m;
  const WallRestitution e(m, {1.59e-3});
  ImpactParameters impact;
  impact.speed           = 0.37;
  const ImpactResult ref = run_impact(impact, m, 1.59e-3, 5.2e-9);
  EXPECT_NEAR(e(0.37), ref.restitution, 2e-3);
  EXPECT_LT(e(0.37), 1.0);
  EXPECT_NEAR(e.largest_rebound(0.37), e(0.37) * 0.37, 1e-3 * 0.37);
  // Of a fill of two sizes, the larger e: the 6.35 mm sphere's at 1 mm/s (0.97 against 0.92).
  const WallRestitution mixed(m, {1.59e-3, 6.35e-3});
  EXPECT_DOUBLE_EQ(mixed(1e-3), std::max(e(1e-3), WallRestitution(m, {6.35e-3})(1e-3)));
}

TEST(ImpactBound, NoContactOfABouncingSphereClosesFasterThanTheBound)
{
  // One 1.59 mm sphere at 5 g, 40 Hz for 10 s (2e7 steps, ~1.2 s) and at 10 g: measured fastest
  // wall contacts 1.17 and 1.45 m/s against bounds of 2.50 and 3.44 m/s; the bound without
  // restitution (0.78, 1.17 m/s) is passed by both.
  for (const double gamma : {5.0, 10.0})
  {
    const Bounced b = bounce(1, 1.59e-3, gamma, 40.0, gamma == 5.0 ? 10.0 : 3.0);
    EXPECT_LE(b.closing.wall, b.bound.wall) << gamma << " g";
    EXPECT_GT(b.closing.wall, b.old_bound) << gamma << " g: the scene must pump for the check to mean something";
  }
}

TEST(ImpactBound, NoContactOfTheBouncing64FillClosesFasterThanTheBound)
{
  // The 64 fill at 5 g, 40 Hz for 1 s (~0.3 s): fastest pair 0.88, wall 0.57 m/s against 5.0
  // and 2.5 m/s. Pairs close faster than walls (1.5x here), as two spheres' speeds add.
  const Bounced b = bounce(64, 1.59e-3, 5.0, 40.0, 1.0);
  EXPECT_LE(b.closing.wall, b.bound.wall);
  EXPECT_LE(b.closing.pair, b.bound.pair);
  EXPECT_GT(b.closing.pair, b.closing.wall);
}
