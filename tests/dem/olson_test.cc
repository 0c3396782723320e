// Olson's viscoelastic law: loss factor from the parameters, restitution convergence in dt
// and its dependence on impact speed.
#include "dem/impact.h"
#include "dem/olson_normal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace pdamp::dem;

TEST(DemOlson, MaximumLossFactorFromParameters)
{
  const MaterialParameters m;
  // docs/design.md section 2: E1 / (2 sqrt(E0 (E0 + E1))) = 0.0837 (paper: 0.083); the
  // formula's value is 0.083683, so 5e-5 absolute is the rounding of the quoted 0.0837.
  EXPECT_NEAR(olson_max_loss_factor(m), 0.0837, 5e-5);
  // The complex modulus of eq. 6 peaks there, at omega tau1 = sqrt(E0/(E0+E1)): scan omega tau1 over
  // [0.1, 10] in steps of 1e-4 relative; 1e-8 absolute covers the scan's discretisation.
  double best = 0.0, best_wt = 0.0;
  for (double wt = 0.1; wt < 10.0; wt *= 1.0001)
  {
    const double eta = olson_loss_factor(m, wt / m.tau1);
    if (eta > best)
    {
      best    = eta;
      best_wt = wt;
    }
  }
  EXPECT_NEAR(best, olson_max_loss_factor(m), 1e-8);
  EXPECT_NEAR(best_wt, std::sqrt(m.E0 / (m.E0 + m.E1)), 1e-3);
  // Dynamic modulus |E(omega)| there: about 206 GPa (docs/design.md section 2; the paper prints
  // 206.8). 0.5 % relative: the value from the parameters is 206.1 GPa.
  const double wt = std::sqrt(m.E0 / (m.E0 + m.E1)), d = 1.0 + wt * wt;
  const double E_re = m.E0 + m.E1 * wt * wt / d, E_im = m.E1 * wt / d;
  EXPECT_NEAR(std::hypot(E_re, E_im), 206e9, 5e-3 * 206e9);
}

TEST(DemOlson, RestitutionConvergesWithDt)
{
  // Reference at dt = 1 ns (t_c/5900). From 0.5 us down to 31 ns the error must fall
  // monotonically at second order (observed order > 1.6 per halving; measured 1.8-2.1) and be
  // below 1e-4 absolute at 31 ns (measured 8.4e-6); at the production step 0.5 us it is 2e-3.
  MaterialParameters m;
  m.friction = 0.0;
  for (const ImpactTarget target : {ImpactTarget::wall, ImpactTarget::sphere})
  {
    ImpactParameters ip;
    ip.target = target;
    const double ref  = run_impact(ip, m, 1.59e-3, 1e-9).restitution;
    double       prev = 0.0;
    for (int level = 0; level < 5; ++level)
    {
      const double dt  = 0.5e-6 / std::pow(2.0, level);
      const double err = std::abs(run_impact(ip, m, 1.59e-3, dt).restitution - ref);
      if (level > 0)
      {
        EXPECT_GT(std::log2(prev / err), 1.6) << pdamp::option_keyword(target) << " dt " << dt;
      }
      if (level == 4)
      {
        EXPECT_LT(err, 1e-4) << pdamp::option_keyword(target);
      }
      prev = err;
    }
  }
}

TEST(DemOlson, RestitutionAgainstSpeedReported)
{
  // Reported, not fixed by the paper: 1.59 mm sphere on the wall at dt = 10 ns. Bounds: the loss
  // factor is at most 0.0837, so e stays well above 0.8 and below 1; e rises with speed because the
  // shorter contact moves omega tau1 past the loss peak.
  const MaterialParameters m;
  ImpactParameters         ip;
  double                   prev = 0.0;
  for (const double v : {0.05, 0.1, 0.2, 0.5, 1.0})
  {
    ip.speed            = v;
    const ImpactResult r = run_impact(ip, m, 1.59e-3, 1e-8);
    std::cout << "[ olson ] v = " << v << " m/s: e = " << r.restitution
              << ", contact time = " << r.contact_time_s << " s\n";
    RecordProperty("restitution_at_" + std::to_string(v), std::to_string(r.restitution));
    EXPECT_GT(r.restitution, 0.85);
    EXPECT_LT(r.restitution, 0.95);
    EXPECT_GT(r.restitution, prev);
    prev = r.restitution;
  }
}

TEST(DemOlson, PaperMidpointIncrementConvergesToHertzAndToExact)
{
  // The paper's eqs. 11-12 as printed (`midpoint`) evaluate alpha^(1/2) at the mean overlap; at
  // contact onset alpha^(1/2) is singular, so with E1 = 0 the peak-force error against Hertz falls
  // only about as dt (order per halving measured 1.04 and 1.24; accepted > 0.9), not as dt^2 as
  // with `exact`. It still meets the DEM acceptance target of 0.5 % at a fine step (10 ns:
  // measured 7.7e-6).
  MaterialParameters m;
  m.E1       = 0.0;
  m.friction = 0.0;
  ImpactParameters ip;
  const double     R = 0.795e-3;
  MaterialParameters exact = m;
  exact.olson_increment    = OlsonIncrement::exact;
  const double reference   = run_impact(ip, exact, 2.0 * R, 1e-9).max_force_n; // Hertz to 1e-8
  double       prev        = 0.0;
  for (int level = 0; level < 3; ++level)
  {
    const double dt  = 4e-8 / std::pow(2.0, level);
    const double err = std::abs(run_impact(ip, m, 2.0 * R, dt).max_force_n / reference - 1.0);
    std::cout << "[ olson midpoint, E1 = 0 ] dt = " << dt << " s: max force error " << err << "\n";
    if (level > 0)
    {
      EXPECT_GT(std::log2(prev / err), 0.9) << "dt " << dt;
    }
    if (level == 2)
    {
      EXPECT_LT(err, 5e-3);
    }
    prev = err;
  }
  // With viscoelasticity both increments converge to one restitution: at 31 ns they agree to
  // 1e-4 absolute (each is within 1e-4 of its own 1 ns reference, see RestitutionConvergesWithDt).
  MaterialParameters visco;
  visco.friction            = 0.0;
  MaterialParameters visco_exact = visco;
  visco_exact.olson_increment    = OlsonIncrement::exact;
  const double dt = 0.5e-6 / 16.0;
  EXPECT_NEAR(run_impact(ip, visco, 1.59e-3, dt).restitution, run_impact(ip, visco_exact, 1.59e-3, dt).restitution,
              1e-4);
}
