// The particles' energy ledger as a run-time guard (dem/ledger_guard.h): the relative residual,
// what passes and what stops a run, with the message the CLI prints (exit 1 there, as every
// std::runtime_error of a run: tests/apps/step_cli_test.cc, ContactGuards). A real shaken bed
// passes it at every check (tests/dem/ledger_test.cc runs two through run_shake).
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
