// Elastic limit (olson with E1 = 0, mu = 0) against Hertz closed forms, sphere-wall and
// sphere-sphere, and second-order convergence in dt.
#include "dem/contact_kinematics.h"
#include "dem/impact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::dem;
using pdamp::pi;

namespace
{
  struct Closed
  {
    double overlap, force, time;
  };

  /// Closed forms for F = 4/3 E* sqrt(R*) alpha^1.5 (Johnson 1985, sec. 11.4).
  Closed hertz(const MaterialParameters& m, double R, bool wall, double v_rel)
  {
    const double mass   = m.density * 4.0 / 3.0 * pi * R * R * R;
    const double E_star = m.E0 / ((wall ? 1.0 : 2.0) * (1.0 - m.poisson * m.poisson));
    const double R_star = wall ? R : 0.5 * R, m_star = wall ? mass : 0.5 * mass;
    const double a      = hertz_max_overlap(E_star, R_star, m_star, v_rel);
    return {a, 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(a, 1.5),
            hertz_contact_time(E_star, R_star, m_star, v_rel)};
  }

  /// E1 = 0 with the `exact` increment: then the law is Hertz at every step, so the errors below
  /// are the integrator's alone (the paper's `midpoint` increment adds a dt^1.5 onset error,
  /// measured in olson_test.cc).
  MaterialParameters elastic()
  {
    MaterialParameters m;
    m.E1              = 0.0;
    m.friction        = 0.0;
    m.olson_increment = OlsonIncrement::exact;
    return m;
  }

  class DemHertzImpact : public ::testing::TestWithParam<ImpactTarget>
  {};
} // namespace

TEST_P(DemHertzImpact, ClosedFormsAtFineStep)
{
  // dt = 1e-8 s is t_c/600; the error is 2e-6 relative (measured), so 0.5 % (relative, the
  // DEM acceptance target) checks the law and the measurement without being tight on the
  // integrator.
  const MaterialParameters m = elastic();
  ImpactParameters         ip;
  ip.target = GetParam();
  ip.speed  = 0.2;
  const bool   wall = ip.target == ImpactTarget::wall;
  const double R    = 0.795e-3;
  const Closed c    = hertz(m, R, wall, wall ? ip.speed : 2.0 * ip.speed);
  const ImpactResult r = run_impact(ip, m, 2.0 * R, 1e-8);
  EXPECT_NEAR(r.max_overlap_m, c.overlap, 5e-3 * c.overlap);
  EXPECT_NEAR(r.max_force_n, c.force, 5e-3 * c.force);
  EXPECT_NEAR(r.contact_time_s, c.time, 5e-3 * c.time);
  // Elastic: restitution 1 to the scheme's error (1e-6 absolute at 600 steps per contact).
  EXPECT_NEAR(r.restitution, 1.0, 1e-6);
}

TEST_P(DemHertzImpact, SecondOrderInDt)
{
  // Halving dt must divide each error by about 4: observed order log2(e(dt)/e(dt/2)) within
  // [1.8, 2.2] from dt = t_c/150 on (asymptotic range; measured 1.99-2.0).
  const MaterialParameters m = elastic();
  ImpactParameters         ip;
  ip.target = GetParam();
  const bool   wall = ip.target == ImpactTarget::wall;
  const double R    = 0.795e-3;
  const Closed c    = hertz(m, R, wall, wall ? ip.speed : 2.0 * ip.speed);
  double prev[3] = {0.0, 0.0, 0.0};
  for (int level = 0; level < 3; ++level)
  {
    const double       dt = 4e-8 / std::pow(2.0, level);
    const ImpactResult r  = run_impact(ip, m, 2.0 * R, dt);
    const double err[3] = {std::abs(r.max_overlap_m / c.overlap - 1.0),
                           std::abs(r.max_force_n / c.force - 1.0),
                           std::abs(r.contact_time_s / c.time - 1.0)};
    if (level > 0)
    {
      for (int q = 0; q < 3; ++q)
      {
        const double order = std::log2(prev[q] / err[q]);
        EXPECT_GT(order, 1.8) << "quantity " << q << " dt " << dt;
        EXPECT_LT(order, 2.2) << "quantity " << q << " dt " << dt;
      }
    }
    std::copy(err, err + 3, prev);
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, DemHertzImpact, ::testing::Values(ImpactTarget::wall, ImpactTarget::sphere));
