// Friction and momentum: rolling at 5/7 of the initial speed, the oblique-impact
// sliding/rolling transition, equal and opposite pair forces, momentum conservation.
#include "dem/granular_stepper.h"
#include "dem/impact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::dem;
using pdamp::pi;

TEST(DemFriction, SlidingSphereRollsAtFiveSevenths)
{
  // Sphere resting on the floor, launched at v0 with no spin: Coulomb friction (eq. 13) decelerates
  // it and spins it up until v = omega R, at t* = 2 v0/(7 mu g), then v = 5/7 v0 (rigid-body theory).
  // 1e-3 relative: the normal force rings a little after the start (the viscoelastic spring is not
  // preloaded), which modulates the friction; the sliding-phase chatter is mu g dt ~ 1e-6 m/s.
  MaterialParameters m;
  StepperSetup       s;
  s.material    = m;
  s.dt          = 0.5e-6;
  s.inside_size = Eigen::Vector3d(50e-3, 10e-3, 10e-3);
  const double R = 0.795e-3, mass = m.density * 4.0 / 3.0 * pi * R * R * R;
  const double E = m.E0 / (1.0 - m.poisson * m.poisson);
  const double alpha0 = std::pow(mass * 9.81 / (4.0 / 3.0 * E * std::sqrt(R)), 2.0 / 3.0);
  Particles p;
  const double v0 = 0.1;
  p.add(Eigen::Vector3d(-20e-3, 0.0, -5e-3 + R - alpha0), Eigen::Vector3d(v0, 0.0, 0.0), R, m.density);
  GranularStepper<OlsonLaw> st(p, s);
  const double t_star = 2.0 * v0 / (7.0 * m.friction * 9.81);
  const pdamp::CavityMotion rest;
  while (st.time() < 1.5 * t_star)
    st.step(rest);
  const Particles& q = st.particles();
  EXPECT_NEAR(q.velocity_world[0].x(), 5.0 / 7.0 * v0, 1e-3 * v0);
  // Rolling: contact point at rest, |v - omega R| far below v0 (1e-4 relative).
  EXPECT_NEAR(q.velocity_world[0].x() - R * q.omega_world[0].y(), 0.0, 1e-4 * v0);
}

TEST(DemFriction, ObliqueImpactSlidingRollingTransition)
{
  // Rigid-body impulse theory with Coulomb sliding: the contact slides throughout if
  // tan(theta) > 7/2 mu (1 + e); then the tangential restitution is
  // beta = -1 + 7/2 mu (1 + e)/tan(theta); otherwise it ends rolling, beta = 0.
  // Tolerance 2e-3 absolute on beta: sliding is exact for eq. 13 (measured agreement 1e-5); when
  // rolling the sign-switching friction chatters by 7/2 mu F dt / m ~ 1e-3 of v_t at dt = 10 ns.
  const MaterialParameters m;
  ImpactParameters         ip;
  const double             theta_c_deg = std::atan(3.5 * m.friction * (1.0 + 0.906)) * 180.0 / pi;
  for (const double deg : {20.0, 40.0, 55.0, 60.0, 70.0, 80.0})
  {
    ip.angle_deg         = deg;
    const ImpactResult r = run_impact(ip, m, 1.59e-3, 1e-8);
    const double       slide = 3.5 * m.friction * (1.0 + r.restitution) / std::tan(deg * pi / 180.0);
    if (deg < theta_c_deg - 2.0)
    {
      EXPECT_NEAR(r.tangential_restitution, 0.0, 2e-3) << deg;
    }
    else if (deg > theta_c_deg + 2.0)
    {
      EXPECT_NEAR(r.tangential_restitution, -1.0 + slide, 2e-3) << deg;
    }
  }
}

namespace
{
  template <class Law>
  void check_pair_collision(const char* law_name)
  {
    // Two spheres, oblique, spinning: at every step the pair force on one is minus that on the
    // other (1e-15 relative: the same vector is added and subtracted), and total momentum stays
    // constant (1e-13 relative: round-off of 2 additions per step over ~1000 steps).
    StepperSetup s;
    s.material.contact_law   = law_name;
    s.dt                     = 1e-8;
    s.inside_size            = Eigen::Vector3d::Constant(20e-3);
    s.options.gravity_world  = Eigen::Vector3d::Zero();
    const double R           = 0.795e-3;
    Particles    p;
    p.add(Eigen::Vector3d(-R - 1e-8, 0.0, -0.1 * R), Eigen::Vector3d(0.2, 0.01, 0.1), R, 7900.0);
    p.add(Eigen::Vector3d(0.8 * R + 1e-8, 0.0, 0.1 * R), Eigen::Vector3d(-0.1, 0.0, -0.05), 0.8 * R, 7900.0);
    p.omega_world[0] = Eigen::Vector3d(10.0, 200.0, -30.0);
    GranularStepper<Law> st(p, s);
    auto momentum = [&]() {
      const Particles& q = st.particles();
      return Eigen::Vector3d(q.mass(0) * q.velocity_world[0] + q.mass(1) * q.velocity_world[1]);
    };
    const Eigen::Vector3d P0 = momentum();
    bool touched = false;
    for (int k = 0; k < 8000; ++k)
    {
      st.step(pdamp::CavityMotion{});
      const Particles& q = st.particles();
      const double f = q.force_world[0].norm();
      touched = touched || f > 0.0;
      EXPECT_LE((q.force_world[0] + q.force_world[1]).norm(), 1e-15 * f);
      EXPECT_LE((momentum() - P0).norm(), 1e-13 * P0.norm());
    }
    EXPECT_TRUE(touched);
  }
} // namespace

TEST(DemFriction, PairForcesEqualOppositeMomentumConservedOlson)
{
  check_pair_collision<OlsonLaw>("olson");
}

TEST(DemFriction, PairForcesEqualOppositeMomentumConservedHertzMindlin)
{
  check_pair_collision<HertzMindlinLaw>("hertz-mindlin");
}
