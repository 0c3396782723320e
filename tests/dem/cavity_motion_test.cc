// Moving walls: a particle resting on an accelerating floor follows it, the cavity
// feels its weight plus inertia, a rotated cavity works alike, and no particle escapes when shaken.
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::dem;
using pdamp::pi;

namespace
{
  /// Rest overlap of a sphere on the floor under load m g_eff, long-time modulus (E0 branch).
  double rest_overlap(const MaterialParameters& m, double R, double load)
  {
    const double E = m.E0 / (1.0 - m.poisson * m.poisson);
    return std::pow(load / (4.0 / 3.0 * E * std::sqrt(R)), 2.0 / 3.0);
  }
} // namespace

TEST(DemCavityMotion, ParticleOnAcceleratingFloorFollowsIt)
{
  // Floor accelerating upward at a = 0.5 g (below lift-off): the sphere must move with it. Checks:
  // velocity equal to the floor's (1e-3 relative at the end: the contact rings at its natural
  // frequency after the start with an amplitude of the overlap change); gap to the floor constant
  // to 1e-8 m (overlaps are ~1e-8 m, so this is "in contact"); mean force on the cavity -m (g + a)
  // (1 % relative over the last 20 % of the run, averaging the ringing).
  const MaterialParameters m;
  StepperSetup             s;
  s.material = m;
  const double R = 0.795e-3, mass = m.density * 4.0 / 3.0 * pi * R * R * R, g = 9.81, a = 0.5 * g;
  Particles    p;
  const double h = 0.5 * s.inside_size.z();
  p.add(Eigen::Vector3d(0.0, 0.0, -h + R - rest_overlap(m, R, mass * g)), Eigen::Vector3d::Zero(), R, m.density);
  GranularStepper<OlsonLaw> st(p, s);
  const double T = 0.02;
  double fz_sum = 0.0;
  int    n_avg  = 0;
  while (st.time() < T)
  {
    const double        t = st.time() + s.dt;
    pdamp::CavityMotion c;
    c.position_world.z() = 0.5 * a * t * t;
    c.velocity_world.z() = a * t;
    st.step(c);
    const double gap = st.particles().position_world[0].z() - (c.position_world.z() - h + R);
    EXPECT_LT(std::abs(gap), 1e-8);
    if (t > 0.8 * T)
    {
      fz_sum += st.wrench().force_world.z();
      ++n_avg;
    }
  }
  EXPECT_NEAR(st.particles().velocity_world[0].z(), a * T, 1e-3 * a * T);
  EXPECT_NEAR(fz_sum / n_avg, -mass * (g + a), 1e-2 * mass * (g + a));
}

TEST(DemCavityMotion, RotatedCavityFloorIsItsOwnMinusZ)
{
  // Cavity turned 90 degrees about world x: its floor (-z in the cavity frame) faces world +y.
  // With gravity along world -y a sphere rests on it: the force on the cavity is its weight
  // (1e-6 relative after settling, the contact's ringing decays through viscoelasticity) and the
  // moment about the inside centre is arm x force.
  const MaterialParameters m;
  StepperSetup             s;
  s.material = m;
  s.options.gravity_world = Eigen::Vector3d(0.0, -9.81, 0.0);
  s.motion.rotation_world << 1, 0, 0, 0, 0, -1, 0, 1, 0; // columns: cavity axes in world
  const double R = 0.795e-3, mass = m.density * 4.0 / 3.0 * pi * R * R * R;
  const double h = 0.5 * s.inside_size.z();
  Particles    p;
  // Cavity -z axis = world -y: the floor is at world y = -h.
  p.add(Eigen::Vector3d(1e-3, -h + R - rest_overlap(m, R, mass * 9.81), 0.0), Eigen::Vector3d::Zero(), R, m.density);
  GranularStepper<OlsonLaw> st(p, s);
  for (int k = 0; k < 40000; ++k)
    st.step(s.motion);
  const pdamp::CavityWrench& w = st.wrench();
  EXPECT_NEAR(w.force_world.y(), -mass * 9.81, 1e-6 * mass * 9.81);
  EXPECT_NEAR(w.force_world.x(), 0.0, 1e-9 * mass * 9.81);
  const Eigen::Vector3d arm(1e-3, -h, 0.0);
  EXPECT_NEAR(w.moment_world.z(), arm.cross(w.force_world).z(), 1e-6 * mass * 9.81 * h);
}

TEST(DemCavityMotion, NoParticleEscapesAtTenG)
{
  // 64 spheres, 10 g at 40 Hz (sin form), 0.5 s: every centre stays inside the cavity less one
  // radius plus the largest plausible overlap (1 % of the radius; measured overlaps are < 0.1 %).
  ShakeSetup s;
  s.shake.amplitude = 10.0 * 9.81 / std::pow(2.0 * pi * 40.0, 2);
  s.shake.duration  = 0.5;
  s.shake.window    = 0.5;
  s.settle_s        = 0.01;
  ParticlesParameters pp;
  const Particles     p = random_fill(pp, s.stepper.material, s.stepper.inside_size);
  const Eigen::Vector3d half = 0.5 * s.stepper.inside_size;
  double worst = -1.0;
  s.sample_interval_s = 1e-4;
  // The sampled ledger gives no positions, so check via a stepper of our own with the same motion.
  StepperSetup ss = s.stepper;
  GranularStepper<OlsonLaw> st(p, ss);
  const double R = 0.5 * pp.diameter;
  while (st.time() < s.settle_s + s.shake.duration)
  {
    st.step(shake_motion(s.shake, st.time() + ss.dt - s.settle_s));
    if (st.n_steps() % 50 == 0)
      for (const Eigen::Vector3d& x : st.particles().position_world)
      {
        const Eigen::Vector3d pc = st.cavity().to_cavity(x);
        for (int d = 0; d < 3; ++d)
          worst = std::max(worst, std::abs(pc[d]) - (half[d] - R));
      }
  }
  EXPECT_LT(worst, 0.01 * R);
  EXPECT_GT(st.ledger().dissipated(), 0.0);
}

TEST(DemCavityMotion, RotatedCavityFindsWallContactsRightAfterARebuild)
{
  // The cavity tilted by 0.1 rad about y; a sphere pressed 0.1 um into its floor, 2 mm from the
  // centre along -x (cavity frame). Measured along the world's z axis the sphere looks 0.2 mm
  // clear of the floor, so a wall pass that takes the cavity's axes for the world's right after
  // a neighbour rebuild (the constructor's, here) misses the contact. The initial forces must
  // hold it: one wall contact, and a force on the cavity along minus its floor normal with the
  // Hertz magnitude 4/3 E* sqrt(R) alpha^1.5 of hertz-mindlin at rest (no damping force, no
  // tangential spring yet; E* = E/(1-nu^2) on a rigid wall). Relative 1e-6: the 0.1 um overlap
  // is set through the rotation to ~1e-19 m of rounding (1e-12 relative), far inside that.
  MaterialParameters m;
  m.contact_law = "hertz-mindlin";
  StepperSetup s;
  s.material                   = m;
  s.options.gravity_world      = Eigen::Vector3d::Zero();
  s.motion.rotation_world      = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  s.motion.position_world      = Eigen::Vector3d(0.3, 0.0, 0.01);
  const double          R      = 0.795e-3, alpha = 1e-7;
  const Eigen::Vector3d local(-2e-3, 0.0, -0.5 * s.inside_size.z() + R - alpha);
  Particles             p;
  p.add(s.motion.position_world + s.motion.rotation_world * local, Eigen::Vector3d::Zero(), R, m.density);
  const Eigen::Vector3d world_offset = s.motion.rotation_world * local;
  ASSERT_GT(0.5 * s.inside_size.z() + world_offset.z(), R + 1e-4); // clear along world z
  GranularStepper<HertzMindlinLaw> st(std::move(p), s);
  EXPECT_EQ(st.n_touching_walls(), 1u);
  const double          E_star = m.youngs_modulus / (1.0 - m.poisson * m.poisson);
  const double          hertz  = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(alpha, 1.5);
  const Eigen::Vector3d floor_normal = s.motion.rotation_world.col(2);
  EXPECT_NEAR(-st.wrench().force_world.dot(floor_normal) / hertz, 1.0, 1e-6);
}
