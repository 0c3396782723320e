// The particles' energy ledger as a run-time guard (dem/ledger_guard.h): the relative residual
// and a mechanism's dissipation that falls between checks, what passes and what stops a run,
// with the message the CLI prints (exit 1 there, as every std::runtime_error of a run:
// tests/apps/step_cli_test.cc, ContactGuards). A real shaken bed passes both at every check
// (tests/dem/ledger_test.cc runs two through run_shake; the coupled runs check every cycle).
#include "dem/contact_law_registry.h"
#include "dem/ledger_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace pdamp::dem;

namespace
{
  /// A bed that took 1 mJ from the walls, lost 0.2 mJ of potential energy and dissipated
  /// `dissipated` [J]: residual 1.2e-3 - dissipated.
  EnergyLedger ledger(const double dissipated)
  {
    EnergyLedger l;
    l.work_walls         = 1e-3;
    l.initial_mechanical = 0.0;
    l.gravitational      = -0.2e-3;
    l.dissipated_normal  = dissipated;
    return l;
  }
} // namespace

TEST(LedgerGuard, RelativeErrorIsTheResidualOverTheTurnoverAndInfiniteWhenNotFinite)
{
  EXPECT_DOUBLE_EQ(relative_ledger_error(-2e-9, 1e-3), 2e-6);
  EXPECT_EQ(relative_ledger_error(0.0, 0.0), 0.0); // nothing turned over, nothing lost
  EXPECT_TRUE(std::isinf(relative_ledger_error(1e-20, 0.0)));
  EXPECT_TRUE(std::isinf(relative_ledger_error(std::numeric_limits<double>::quiet_NaN(), 1.0)));
  EXPECT_TRUE(std::isinf(relative_ledger_error(0.0, std::numeric_limits<double>::infinity())));
  EXPECT_DOUBLE_EQ(turnover(ledger(1.2e-3)), 1e-3 + 0.2e-3 + 1.2e-3);
}

TEST(LedgerGuard, AResidualWithinTheTolerancePasses)
{
  // A leak of half the tolerance of the 2.4 mJ turnover.
  EXPECT_NO_THROW(check_ledger(ledger(1.2e-3 - 0.5 * ledger_tolerance * 2.4e-3), 0.1));
  EXPECT_NO_THROW(check_ledger(ledger(1.2e-3), 0.1));
}

TEST(LedgerGuard, TheIntegratorsEndTermsAreAllowedWhateverTheTurnover)
{
  // A loaded stiff contact at a coarse step: the residual is velocity Verlet's end term
  // (energy_ledger.h), here 40 % of the turnover, and nothing beyond it: accepted. The same
  // residual with end terms of only a tenth of it is a leak: refused.
  EnergyLedger l = ledger(1.2e-3 - 0.4 * 2.4e-3);
  l.verlet_end_terms = 0.4 * 2.4e-3 * 1.0000001;
  EXPECT_NO_THROW(check_ledger(l, 0.1));
  l.verlet_end_terms = 0.04 * 2.4e-3;
  EXPECT_THROW(check_ledger(l, 0.1), std::runtime_error);
}

TEST(LedgerGuard, AResidualBeyondTheToleranceOrNotFiniteStopsTheRunWithTheMessage)
{
  for (const double dissipated : {1.2e-3 - 2.0 * ledger_tolerance * 2.4e-3, std::numeric_limits<double>::quiet_NaN()})
  {
    try
    {
      check_ledger(ledger(dissipated), 0.25);
      FAIL() << "the ledger guard passed a dissipated energy of " << dissipated;
    }
    catch (const std::runtime_error& e)
    {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("energy ledger at t = 0.25 s: residual ", 0), 0u) << what;
      EXPECT_NE(what.find("beyond twice the integrator's end terms"), std::string::npos) << what;
      EXPECT_NE(what.find("(limit 0.0001): the run went unstable (reduce time/dt)"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

// Energy created by a contact law (dem/ledger_guard.h): the ledger closes (the created energy is
// booked as negative dissipation), so the residual passes; a mechanism's dissipation falling
// between checks stops the run.
namespace
{
  /// One sphere at `speed`, `angle_deg` from the normal, onto the floor of a box 20 diameters
  /// wide, no gravity; its first overlap `phase` of a step's approach after the start (where the
  /// coarse step's samples fall in the contact). Stepped until 3 steps after it left the floor.
  struct FloorImpact
  {
    double kinetic_ratio; // kinetic energy after / before (e^2 for a normal impact) [-]
    EnergyLedger ledger;  // at the end
    std::string  stopped; // the check's message; empty when it passed
  };

  FloorImpact floor_impact(const double diameter, const double speed, const double angle_deg, const double dt,
                           const double phase)
  {
    StepperSetup s;
    s.dt                    = dt;
    s.inside_size           = Eigen::Vector3d::Constant(20.0 * diameter);
    s.options.gravity_world = Eigen::Vector3d::Zero();
    const double R = 0.5 * diameter, th = angle_deg * 3.14159265358979323846 / 180.0;
    Particles    p;
    p.add(Eigen::Vector3d(0.0, 0.0, -10.0 * diameter + R + phase * speed * std::cos(th) * dt),
          Eigen::Vector3d(speed * std::sin(th), 0.0, -speed * std::cos(th)), R, s.material.density);
    auto         st     = make_stepper(std::move(p), s);
    const auto   energy = [&] { return st->ledger().kinetic_translational + st->ledger().kinetic_rotational; };
    const double before = energy();
    st->check_ledger(0.0); // the reference: nothing dissipated yet
    bool touched = false;
    for (int free = 0; free < 3;)
    {
      st->step(pdamp::CavityMotion{});
      if (st->n_touching_walls() > 0)
        touched = true;
      else if (touched)
        ++free;
    }
    FloorImpact r{energy() / before, st->ledger(), ""};
    try
    {
      st->check_ledger(st->time());
    }
    catch (const std::runtime_error& e)
    {
      r.stopped = e.what();
    }
    return r;
  }

  double collision_time(const double diameter, const double speed)
  {
    Particles p;
    p.add(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.5 * diameter, MaterialParameters{}.density);
    return make_stepper(std::move(p), StepperSetup{})->collision_time(speed);
  }
} // namespace

TEST(LedgerGuard, ADissipationThatFallsBetweenChecksStopsTheRunWithTheMessage)
{
  EnergyLedger now = ledger(1.2e-3); // closed: residual 0
  now.dissipated_friction_pw = -1e-9;
  now.dissipated_normal      = 1.2e-3 + 1e-9;
  DissipationMark before;    // construction: nothing dissipated
  before.time_s = 0.5;
  // 1e-9 J fallen is below 1e-4 of the 2.4 mJ turnover: passes; 1e-6 J does not.
  EXPECT_NO_THROW(check_dissipation(now, before, 0.75));
  now.dissipated_friction_pw = -1e-6;
  now.dissipated_normal      = 1.2e-3 + 1e-6;
  try
  {
    check_dissipation(now, before, 0.75);
    FAIL() << "a friction dissipation that fell by 1 uJ passed";
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("energy ledger at t = 0.75 s: friction particle-wall dissipation fell by 1e-06 J since t = "
                         "0.5 s (allowed ",
                         0),
              0u)
      << what;
    EXPECT_NE(what.find("the contact law created energy (reduce time/dt)"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // The end terms at both checks are allowed on top (the open contacts' Verlet shadow).
  before.end_terms = 0.6e-6;
  EXPECT_NO_THROW(check_dissipation(now, before, 0.75));
  // Measured from the mark, not from zero: a dissipation that only grew passes.
  before = dissipation_mark(now, 0.75);
  now.dissipated_normal += 1e-6;
  now.work_walls += 1e-6;
  EXPECT_NO_THROW(check_dissipation(now, before, 1.0));
}

TEST(LedgerGuard, AWallImpactAtACoarseStepThatCreatesEnergyIsStopped)
{
  // The 0.79 mm sphere at 1 m/s, dt = t_c / 2.5 (docs/speed-accuracy part (e): olson creates
  // energy from t_c / 2.4 on, and at t_c / 2.5 where the samples fall decides): first overlap
  // 0.8 of a step in, it leaves with 1.24 x its kinetic energy, the normal dissipation -2.4e-7 J
  // of a 4.9e-7 J turnover; 0.37 of a step in, 0.93 x, and the check passes.
  const double dt = collision_time(0.79e-3, 1.0) / 2.5;
  const auto   created = floor_impact(0.79e-3, 1.0, 0.0, dt, 0.8);
  ASSERT_GT(created.kinetic_ratio, 1.1) << "the scene must create energy";
  EXPECT_LT(std::abs(created.ledger.residual()), 1e-12 * turnover(created.ledger)) << "the residual cannot see it";
  EXPECT_NE(created.stopped.find("normal dissipation fell by"), std::string::npos) << created.stopped;
  const auto lost = floor_impact(0.79e-3, 1.0, 0.0, dt, 0.37);
  ASSERT_LT(lost.kinetic_ratio, 1.0);
  EXPECT_EQ(lost.stopped, "");
}

TEST(LedgerGuard, TheFrictionChatterOfAnObliqueImpactAtThePapersStepIsStopped)
{
  // The 0.79 mm sphere at 0.5 m/s, 5 degrees from the normal, at 0.5 us (chart (e), Coulomb sign
  // chatter: e_t = -2.14): its slip stops in the contact, the always-sliding force flips it every
  // step and the friction dissipation ends at -7.2e-10 J, 1.2 % of the 6e-8 J turnover. At 0.1 us
  // it ends positive (5.4e-10 J) and the check passes; so does the 20-degree impact at 0.5 us,
  // whose slip does not stop.
  const auto chatter = floor_impact(0.79e-3, 0.5, 5.0, 0.5e-6, 0.37);
  ASSERT_LT(chatter.ledger.dissipated_friction_pw, 0.0);
  EXPECT_NE(chatter.stopped.find("friction particle-wall dissipation fell by"), std::string::npos) << chatter.stopped;
  EXPECT_EQ(floor_impact(0.79e-3, 0.5, 5.0, 0.1e-6, 0.37).stopped, "");
  EXPECT_EQ(floor_impact(0.79e-3, 0.5, 20.0, 0.5e-6, 0.37).stopped, "");
}
