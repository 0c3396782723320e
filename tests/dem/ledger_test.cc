// Energy ledger: a frictionless elastic bed in a closed box conserves energy to the
// scheme's order; the dissipative ledger closes over a shaken run.
#include "dem/granular_stepper.h"
#include "dem/initial_fill.h"
#include "dem/shake.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace pdamp::dem;

namespace
{
  /// Largest |E(t) - E(0)| / E_kin(0) of a frictionless elastic gas of 20 spheres in a 6 mm box.
  double elastic_drift(double dt, double& residual_rel)
  {
    // `exact` increment: with it the E1 = 0 law is a potential force (Hertz), so the energy the
    // ledger stores, 8/15 E* sqrt(R*) alpha^2.5, is the law's own and only the integrator drifts.
    MaterialParameters m;
    m.E1              = 0.0;
    m.friction        = 0.0;
    m.olson_increment = OlsonIncrement::exact;
    ParticlesParameters pp;
    pp.count    = 20;
    pp.diameter = 1.0e-3;
    pp.seed     = 7;
    StepperSetup s;
    s.material    = m;
    s.dt          = dt;
    s.inside_size = Eigen::Vector3d::Constant(6e-3);
    Particles p   = random_fill(pp, m, s.inside_size, 0.05e-3);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 0.1);
    for (auto& v : p.velocity_world)
      v = Eigen::Vector3d(g(rng), g(rng), g(rng));
    GranularStepper<OlsonLaw> st(p, s);
    const EnergyLedger L0 = st.ledger();
    double drift = 0.0;
    while (st.time() < 2e-3)
    {
      st.step(pdamp::CavityMotion{});
      if (st.n_steps() % 10 == 0)
        drift = std::max(drift, std::abs(st.ledger().mechanical() - L0.mechanical()));
    }
    residual_rel = std::abs(st.ledger().residual()) / L0.kinetic_translational;
    return drift / L0.kinetic_translational;
  }
} // namespace

TEST(DemLedger, ElasticClosedBoxConservesEnergyToSecondOrder)
{
  // E = kinetic + gravitational + Hertz energy of open contacts. Velocity-Verlet's energy error is
  // O(dt^2): halving dt must divide the largest drift by about 4 (accepted [3, 5.5]: the gas is
  // chaotic, so the two runs' collision sequences differ slightly), and at dt = 10 ns (t_c/400) the
  // drift stays below 1e-4 of the kinetic energy. The ledger residual is round-off (1e-10 relative).
  double res1 = 0.0, res2 = 0.0;
  const double d1 = elastic_drift(20e-9, res1), d2 = elastic_drift(10e-9, res2);
  EXPECT_GT(d1 / d2, 3.0);
  EXPECT_LT(d1 / d2, 5.5);
  EXPECT_LT(d2, 1e-4);
  EXPECT_LT(res2, 1e-10);
}

namespace
{
  void check_shaken_ledger(const char* law)
  {
    // 64 spheres of 1.59 mm shaken at 5 g, 40 Hz (the peers' level) for 0.03 s after 0.01 s of
    // settling. Residual below 1e-3 of the dissipated energy (the DEM acceptance target,
    // docs/tests.md); by construction it is the O(dt^2) end term dt^2/8 sum |f|^2/m, far smaller.
    ShakeSetup s;
    s.stepper.material.contact_law = law;
    s.settle_s                     = 0.01;
    s.shake.duration               = 0.03;
    s.shake.window                 = 0.03;
    ParticlesParameters pp;
    Particles p = random_fill(pp, s.stepper.material, s.stepper.inside_size);
    double    dissipated = 0.0, residual = 0.0;
    s.sample_interval_s = 1e-3;
    s.on_sample = [&](const ShakeSample& x) {
      dissipated = x.ledger.dissipated();
      residual   = x.ledger.residual();
      EXPECT_GE(x.ledger.dissipated_normal, -1e-12);
    };
    const ShakeResult r = run_shake(s, p);
    EXPECT_GT(dissipated, 0.0);
    EXPECT_LT(std::abs(residual), 1e-3 * dissipated) << law;
    EXPECT_LT(std::abs(r.energy_residual_j), 1e-3 * dissipated) << law;
    EXPECT_GT(r.power_by_mechanism_w.friction_pp_w, 0.0);
    EXPECT_GT(r.power_by_mechanism_w.friction_pw_w, 0.0);
    EXPECT_NEAR(r.power_w,
                r.power_by_mechanism_w.normal_w + r.power_by_mechanism_w.friction_pp_w +
                  r.power_by_mechanism_w.friction_pw_w,
                1e-12 * r.power_w);
  }
} // namespace

TEST(DemLedger, DissipativeLedgerClosesOverShakenRunOlson)
{
  check_shaken_ledger("olson");
}

TEST(DemLedger, DissipativeLedgerClosesOverShakenRunHertzMindlin)
{
  check_shaken_ledger("hertz-mindlin");
}

// The relaxing branch's spring holds energy too (olson_normal.h, stored_energy): with
// tau1 -> infinity (1e3 s, 1e9 x the contact time) the law is elastic with E0 + E1, so at peak
// compression of a wall impact the ledger must show no dissipation: below 1e-4 of the impact
// energy (the `exact` increment makes both branches Hertz at every step; what is left is the
// relaxation over the contact, 3e-6 / 1e3 s, and the ledger's O(dt^2) stagger mid-contact,
// small at dt = 10 ns). Before, only the E0 branch was
// counted as stored: E1 / (E0 + E1) = 15 % of the impact energy showed as dissipated at peak.
// With the paper's tau1 the stored part is positive and below the elastic value.
TEST(DemLedger, RelaxingBranchEnergyIsStoredNotDissipated)
{
  for (const double tau1 : {1e3, MaterialParameters{}.tau1})
  {
    MaterialParameters m;
    m.tau1            = tau1;
    m.friction        = 0.0;
    m.olson_increment = OlsonIncrement::exact;
    StepperSetup s;
    s.material              = m;
    s.options.gravity_world = Eigen::Vector3d::Zero();
    s.dt                    = 1e-8; // ~300 steps per contact: the ledger's O(dt^2) stagger mid-contact is small
    const double R = 0.795e-3, v = 0.3;
    Particles    p;
    p.add(Eigen::Vector3d(0.0, 0.0, -0.5 * s.inside_size.z() + R + 1e-7), Eigen::Vector3d(0.0, 0.0, -v), R, m.density);
    GranularStepper<OlsonLaw> st(p, s);
    const double kinetic0 = st.ledger().kinetic_translational;
    // Step to peak compression: the velocity turns.
    while (st.particles().velocity_world[0].z() < 0.0)
      st.step(pdamp::CavityMotion{});
    const EnergyLedger L = st.ledger();
    ASSERT_GT(L.stored_normal, 0.5 * kinetic0);
    if (tau1 > 1.0)
      EXPECT_LT(std::abs(L.dissipated_normal), 1e-4 * kinetic0) << L.dissipated_normal / kinetic0;
    else
    {
      EXPECT_GT(L.dissipated_normal, 0.0);
      EXPECT_LT(L.dissipated_normal, 0.15 * kinetic0);
    }
    // The residual mid-contact is the scheme's O(dt^2) stagger: measured 1.3e-5 at 10 ns,
    // 3e-2 at 0.5 us (2500 x for 50 x the step).
    EXPECT_LT(std::abs(L.residual()), 1e-4 * kinetic0);
  }
}

// The ledger's residual is velocity Verlet's telescoped end terms and round-off, nothing else
// (dem/ledger_guard.h): a frictional bed shaken at 5 g at a coarse 1 us (5 steps per fastest
// contact of these 1.59 mm spheres), sampled every 0.1 ms, keeps |residual| within its end terms
// plus 1e-12 of the turnover at every sample, although mid-contact the end terms reach 1.3 % of
// the turnover.
TEST(DemLedger, ResidualIsTheIntegratorsEndTermsAtACoarseStep)
{
  ShakeSetup s;
  s.stepper.material.contact_law = "hertz-mindlin";
  s.stepper.dt                   = 1e-6;
  s.settle_s                     = 0.01;
  s.shake.duration               = 0.03;
  s.shake.window                 = 0.03;
  ParticlesParameters pp;
  Particles p = random_fill(pp, s.stepper.material, s.stepper.inside_size);
  double    worst = -1.0, largest_end = 0.0;
  s.sample_interval_s = 1e-4;
  s.on_sample = [&](const ShakeSample& x) {
    const double turn = std::abs(x.ledger.work_walls) + std::abs(x.ledger.mechanical() - x.ledger.initial_mechanical) +
                        std::abs(x.ledger.dissipated());
    if (turn < 1e-8) // the first samples, before the fill has fallen: nothing turned over yet
      return;
    worst       = std::max(worst, (std::abs(x.ledger.residual()) - x.ledger.verlet_end_terms) / turn);
    largest_end = std::max(largest_end, x.ledger.verlet_end_terms / turn);
  };
  (void)run_shake(s, p);
  EXPECT_LT(worst, 1e-12);
  // Measured 1.3 %: a guard on the raw residual at 1e-4 would have stopped this sound run.
  EXPECT_GT(largest_end, 1e-4);
}
