// The full solid stepped explicitly: stable step, refusal above it, energy conservation.
#include "core/constants.h"
#include "fem/solid/solid_eigensolver.h"
#include "fem/solid/solid_factory.h"
#include "solid_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>
#include <string>

using namespace pdamp::fem;

namespace
{
  // The quantity central difference conserves exactly without damping or load (Hughes sec.
  // 9.1, as tests/fem/explicit_stepping_test.cc): 1/2 v^T M v + 1/2 u^T K u - dt^2/8 |K u|^2_{M^-1}.
  double modified_energy(const SolidExplicitStructure& s, double dt)
  {
    const auto&           st = s.setup();
    const Eigen::VectorXd ku = st.stiffness * s.displacement();
    return 0.5 * s.velocity().dot(st.lumped_mass * s.velocity()) + 0.5 * s.displacement().dot(ku) -
           dt * dt / 8.0 * ku.dot(s.apply_mass_inverse(ku));
  }

  SolidExplicitStructure undamped_base_model()
  {
    StructureInputs c       = test::solid_scene("solid");
    c.beam.damping_ratio  = 0.0;
    const SolidModel m(c, test::solid_options(0));
    return SolidExplicitStructure(m.explicit_setup(m.modes(SolidMass::lumped, 12)));
  }
} // namespace

// The power-iteration omega_max against SLEPc's largest eigenvalue of the same pencil: never
// below it (residual bound and margin added on the safe side, solid_explicit_structure.h) and
// at most 2e-3 above (relative: the 1e-3 margin plus the residual bound), so the stable step
// is at most 0.1 % conservative. Base mesh and refinement 1.
TEST(SolidExplicit, StableStepAgainstSlepc)
{
  for (unsigned int r = 0; r <= 1; ++r)
  {
    const SolidModel& m = test::scene_model(r);
    const SolidExplicitStructure s(m.explicit_setup(m.modes(SolidMass::lumped, 12)));
    const double lambda = largest_eigenvalue(s.setup().stiffness, s.setup().lumped_mass);
    const double power  = s.omega_max() * s.omega_max();
    std::printf("  r = %u: lambda_max power iteration %.10e (%u iterations), SLEPc %.10e, "
                "ratio - 1 = %.3e; stable step %.5e s\n",
                r, power, s.power_iterations(), lambda, power / lambda - 1.0, s.stable_step());
    EXPECT_GE(power, lambda * (1.0 - 1e-12));
    EXPECT_LE(power, lambda * (1.0 + 2e-3));
  }
}

// 4000 undamped steps at 0.95 of the stable step from a state that excites every mode
// (random-like velocities, the highest mesh modes included): the modified energy stays
// constant to relative 1e-9 (rounding only: 1e-16 per step, random-walk growth, times the
// condition of M^-1 K ~ 1e9 ... measured ~1e-12); a growing mode would exceed that within
// tens of steps at omega dt = 1.9. The plain energy stays within (omega_max dt)^2 / 4 of it.
TEST(SolidExplicit, UndampedRunConservesEnergy)
{
  SolidExplicitStructure s  = undamped_base_model();
  const double           dt = 0.95 * s.stable_step();
  const Eigen::Index     n  = s.n_unknowns();
  Eigen::VectorXd        v0(n);
  for (Eigen::Index i = 0; i < n; ++i)
    v0[i] = 1e-3 * std::sin(1.7 * static_cast<double>(i)) * (i % 3 == 0 ? 1.0 : -0.5);
  s.set_state(Eigen::VectorXd::Zero(n), v0);
  const double e0 = modified_energy(s, dt);
  const double k0 = s.energies().kinetic;
  for (int i = 0; i < 4000; ++i)
    s.step(dt);
  EXPECT_EQ(s.n_steps(), 4000u);
  EXPECT_TRUE(s.displacement().allFinite());
  const double e1 = modified_energy(s, dt);
  std::printf("  modified energy drift over 4000 steps: %.3e (relative)\n", e1 / e0 - 1.0);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-9);
  const StructureEnergies e = s.energies();
  EXPECT_NEAR((e.kinetic + e.strain) / k0, 1.0, 0.25 * 1.9 * 1.9);
}

// Driven and damped: the ledger (drive and wrench work = stored + dissipated) closes to the
// scheme's O(dt^2) residual (structure.h). Checked by its order: over the same 0.4 ms, halving
// the step divides the residual by 4 (0.25 +- 0.05: the next term is O(dt^4), 1e-2 here).
TEST(SolidExplicit, DampedLedgerResidualIsSecondOrder)
{
  const SolidModel& m = test::scene_model(0);
  const SolidExplicitSetup setup = m.explicit_setup(m.modes(SolidMass::lumped, 12));
  double residual[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k)
  {
    SolidExplicitStructure s(setup);
    s.set_drive(HarmonicDrive{1.0, 3000.0});
    pdamp::CavityWrench w;
    w.force_world  = Eigen::Vector3d(0.1, -0.2, 0.3);
    w.moment_world = Eigen::Vector3d(1e-3, 2e-3, -1e-3);
    const double dt    = (k == 0 ? 0.25 : 0.125) * s.stable_step();
    const int    steps = static_cast<int>(std::lround(4e-4 / dt));
    for (int i = 0; i < steps; ++i)
    {
      // The wrench ramps in over 0.1 ms so that it excites no mesh modes a step resolves badly.
      const double ramp = std::min(1.0, s.time() / 1e-4);
      pdamp::CavityWrench wi;
      wi.force_world  = ramp * w.force_world;
      wi.moment_world = ramp * w.moment_world;
      s.apply_wrench(wi);
      s.step(dt);
    }
    const StructureEnergies e = s.energies();
    EXPECT_GT(e.dissipated, 0.0);
    residual[k] = e.residual() / (std::abs(e.drive_work) + std::abs(e.wrench_work));
  }
  std::printf("  ledger residual / work: %.3e at dt, %.3e at dt/2, ratio %.3f\n", residual[0],
              residual[1], residual[1] / residual[0]);
  EXPECT_NEAR(residual[1] / residual[0], 0.25, 0.05);
}

// A step above the computed stable step is refused with std::invalid_argument naming time/dt
// and the value, before any state changes; the stable step itself is accepted.
TEST(SolidExplicit, StepAboveStableRefused)
{
  const auto s = make_solid_structure(test::solid_scene("solid"), test::solid_options(0));
  EXPECT_EQ(s->model(), "solid");
  const double dt = 1.0001 * s->stable_step();
  try
  {
    s->step(dt);
    ADD_FAILURE() << "step above the stable step accepted";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("time/dt"), std::string::npos) << what;
    EXPECT_NE(what.find("stable step"), std::string::npos) << what;
  }
  EXPECT_EQ(s->time(), 0.0);
  s->step(s->stable_step());
  EXPECT_GT(s->time(), 0.0);
  EXPECT_THROW(s->step(-1.0), std::invalid_argument);
}

// Full explicit model and its modal reduction describe the same structure: the tip
// receptance at 20 Hz (quasi-static, below f1) agrees to relative 2e-3 between the full
// lumped-mass solid and solid-modal with 12 modes (mass matrices differ: consistent vs
// lumped, ~1e-5 on f1; truncation of the stinger-driven tip response: ~1e-3).
TEST(SolidExplicit, FullAndModalReceptanceAgree)
{
  const auto full  = make_solid_structure(test::solid_scene("solid"), test::solid_options(0));
  const auto modal = make_solid_structure(test::solid_scene("solid-modal", 12), test::solid_options(0));
  for (const double f : {20.0, 38.0})
  {
    const std::complex<double> hf = full->tip_receptance(f), hm = modal->tip_receptance(f);
    std::printf("  receptance at %.0f Hz: full %.6e, modal %.6e\n", f, std::abs(hf), std::abs(hm));
    EXPECT_NEAR(std::abs(hf - hm) / std::abs(hf), 0.0, 2e-3) << f << " Hz";
  }
}

// drift(), apply_wrench(), kick() (the coupled order, structure.h) is step() with that wrench
// held: same state to the last bit (the same operations in the same order); a second drift()
// before kick(), or a kick() without drift(), is refused.
TEST(SolidExplicit, DriftKickIsStep)
{
  const SolidModel&        m     = test::scene_model(0);
  const SolidExplicitSetup setup = m.explicit_setup(m.modes(SolidMass::lumped, 12));
  SolidExplicitStructure   a(setup), b(setup);
  pdamp::CavityWrench      w;
  w.force_world  = Eigen::Vector3d(0.0, 0.1, -0.3);
  w.moment_world = Eigen::Vector3d(2e-3, 0.0, 1e-3);
  const double dt = 0.9 * a.stable_step();
  for (SolidExplicitStructure* s : {&a, &b})
    s->set_drive(HarmonicDrive{0.5, 400.0});
  for (int i = 0; i < 50; ++i)
  {
    a.apply_wrench(w);
    a.step(dt);
    b.drift(dt);
    EXPECT_THROW(b.drift(dt), std::logic_error);
    b.apply_wrench(w);
    b.kick();
  }
  EXPECT_EQ((a.displacement() - b.displacement()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.velocity() - b.velocity()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.energies().wrench_work, b.energies().wrench_work);
  EXPECT_THROW(b.kick(), std::logic_error);
}

// The steady start of the full solid (Woodbury solve of the dynamic stiffness with the low-rank
// modal damping, solid_explicit_structure.cc) against the receptance, which sums the damped
// modes' corrections instead: the tip displacement at t = 0 is F Im H and its velocity
// Omega F Re H, to 1e-4 of F |H| at 38 Hz (near f1) and 200 Hz: the receptance's formula takes
// the computed modes as exact eigenvectors (they are to SLEPc's tolerance), an error the
// resonance amplifies by its Q = 250 (measured 1.4e-5 at 38 Hz). Under a held wrench and no drive, the start from rest is the static
// equilibrium: 200 steps leave the tip where it was to 1e-9 relative.
TEST(SolidExplicit, SteadyStartIsTheReceptance)
{
  const SolidModel&        m     = test::scene_model(0);
  const SolidExplicitSetup setup = m.explicit_setup(m.modes(SolidMass::lumped, 12));
  for (const double f : {38.0, 200.0})
  {
    SolidExplicitStructure s(setup);
    const double           F = 1e-3;
    s.set_drive(HarmonicDrive{F, f});
    s.start_from_equilibrium(true, 0.0);
    const std::complex<double> H = s.tip_receptance(f);
    const Eigen::VectorXd      v = s.velocity();
    EXPECT_NEAR(s.tip_displacement(), F * H.imag(), 1e-4 * F * std::abs(H)) << f << " Hz";
    EXPECT_NEAR(v[setup.body_index + 2], 2.0 * pdamp::pi * f * F * H.real(), 2.0 * pdamp::pi * f * 1e-4 * F * std::abs(H))
      << f << " Hz";
  }
  SolidExplicitStructure s(setup);
  pdamp::CavityWrench    w;
  w.force_world.z() = -1e-2;
  s.apply_wrench(w);
  s.start_from_equilibrium(false, 0.0);
  const double u0 = s.tip_displacement();
  ASSERT_LT(u0, 0.0);
  for (int i = 0; i < 200; ++i)
    s.step(0.9 * s.stable_step());
  EXPECT_NEAR(s.tip_displacement(), u0, 1e-9 * std::abs(u0));
}
