// Explicit central-difference stepping: stability at 0.95 of the stable step, refusal above it,
// energy conservation to second order and the energy ledger.
#include "core/constants.h"
#include "fem/beam_model.h"
#include "fem/linear_structure.h"
#include "fem/structure_factory.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace pdamp::fem;
using pdamp::two_pi;

namespace
{
  StructureInputs small_beam(const std::string& mass_matrix, double zeta)
  {
    StructureInputs c;
    c.structure.model     = pdamp::fem::StructureModel::eb;
    c.beam.elements       = 2; // 4 unknowns: 10^6 steps in a few tens of milliseconds
    c.beam.mass_matrix    = pdamp::parse_option<MassMatrix>("beam/mass_matrix", mass_matrix);
    c.beam.damping_ratio  = zeta;
    return c;
  }

  // The quantity central difference conserves exactly without damping or load (Hughes sec.
  // 9.1): E~ = 1/2 v^T M v + 1/2 u^T (K - dt^2/4 K M^-1 K) u, positive definite iff
  // omega_max dt < 2, so its conservation over a long run is the stability proof.
  double modified_energy(const LinearStructure& s, double dt)
  {
    const LinearSystem&   sys = s.system();
    const Eigen::VectorXd ku  = sys.stiffness * s.displacement();
    const Eigen::VectorXd mku = sys.mass.llt().solve(ku);
    return 0.5 * s.velocity().dot(sys.mass * s.velocity()) + 0.5 * s.displacement().dot(ku) -
           dt * dt / 8.0 * ku.dot(mku);
  }
} // namespace

// 10^6 undamped steps at 0.95 of the stable step from a state that excites every mode,
// including the highest (omega_max dt = 1.9), for consistent and lumped mass. E~ stays constant
// to relative 1e-9 (rounding only: ~1e-16 per step, random-walk growth sqrt(1e6), times the
// condition of M^-1 K ~ 1e4); a growing mode would exceed that within a few hundred steps.
TEST(FemExplicitStepping, StableForMillionStepsAt095)
{
  for (const std::string mm : {"consistent", "lumped"})
  {
    LinearStructure s(build_system(small_beam(mm, 0.0)));
    const double    dt = 0.95 * s.stable_step();
    Eigen::VectorXd u0(4), v0(4);
    u0 << 1e-4, -2e-3, 3e-4, 1e-3;
    v0 << -0.01, 0.5, 0.02, -0.3;
    s.set_state(u0, v0);
    const double e0 = modified_energy(s, dt);
    for (int i = 0; i < 1000000; ++i)
      s.step(dt);
    EXPECT_EQ(s.n_steps(), 1000000u);
    EXPECT_TRUE(s.displacement().allFinite());
    EXPECT_NEAR(modified_energy(s, dt) / e0, 1.0, 1e-9) << mm;
  }
}

// A step above 2/omega_max is refused with std::invalid_argument naming time/dt, before the
// state changes; the stable step itself is accepted.
TEST(FemExplicitStepping, RefusedAboveStableStep)
{
  for (const std::string model : {"eb", "eb-modal", "lumped"})
  {
    StructureInputs c   = small_beam("consistent", 0.002);
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    const auto s      = make_structure(c);
    try
    {
      s->step(1.0001 * s->stable_step());
      ADD_FAILURE() << model << ": step above the stable step accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("time/dt"), std::string::npos) << e.what();
    }
    EXPECT_EQ(s->time(), 0.0);
    EXPECT_THROW(s->step(0.0), std::invalid_argument);
    EXPECT_NO_THROW(s->step(s->stable_step()));
  }
}

// Undamped, unloaded mode-1 vibration: central difference keeps E~ and so E = 1/2 v M v +
// 1/2 u K u oscillates with relative amplitude exactly (omega_1 dt)^2 / 4 (from E~ at the
// turning points), second order in dt: halving dt divides the deviation by 4. The check is
// relative 1e-3 on the predicted deviation (the sampled maximum misses the turning point by
// O((omega dt)^2)) and on the ratio 4.
TEST(FemExplicitStepping, EnergyConservedToSecondOrder)
{
  const BeamModel m   = build_beam_model(small_beam("consistent", 0.0).beam, TipBody{},
                                         MassMatrix::consistent, 0.3048);
  double          deviation[2];
  for (int k = 0; k < 2; ++k)
  {
    LinearStructure s(m.system);
    const double    w1 = m.modes.omega[0];
    const double    dt = 1e-4 / (k + 1); // stable step 1.3e-4 s
    s.set_state(1e-3 * m.modes.shapes.col(0), Eigen::VectorXd::Zero(4));
    const double e0    = s.energies().initial_stored;
    double       worst = 0.0;
    const int    n     = static_cast<int>(two_pi / w1 / dt) + 1;
    for (int i = 0; i < n; ++i)
    {
      s.step(dt);
      const StructureEnergies e = s.energies();
      worst = std::max(worst, std::abs(e.kinetic + e.strain - e0) / e0);
    }
    EXPECT_NEAR(worst / (w1 * w1 * dt * dt / 4.0), 1.0, 1e-3);
    deviation[k] = worst;
  }
  EXPECT_NEAR(deviation[0] / deviation[1], 4.0, 4e-3);
}

// Damped, driven, with a wrench: drive work + wrench work = stored + dissipated up to the
// scheme's residual, which is O(dt^2) (structure.h). The largest residual over the run,
// relative to the largest stored + dissipated energy of the run (the drive work itself passes
// through zero early on), falls by 4 (within 10 %: the maximum is sampled on an oscillating
// quantity) when dt is halved (measured 1.26e-5 -> 3.14e-6), and is below 1e-4 at the finer step.
TEST(FemExplicitStepping, EnergyLedgerClosesToSecondOrder)
{
  double worst[2];
  for (int k = 0; k < 2; ++k)
  {
    StructureInputs c = small_beam("consistent", 0.01);
    c.beam.elements = 4;
    LinearStructure s(build_system(c));
    const double    dt = 3e-5 / (k + 1); // stable step 3.6e-5 s
    s.set_drive(HarmonicDrive{2e-3, 38.0});
    double    residual = 0.0, scale = 0.0;
    const int n = static_cast<int>(0.5 / dt);
    for (int i = 0; i < n; ++i)
    {
      pdamp::CavityWrench w;
      w.force_world.z()  = 1e-3 * std::sin(two_pi * 50.0 * s.time());
      w.moment_world.y() = 1e-5;
      s.apply_wrench(w);
      s.step(dt);
      const StructureEnergies e = s.energies();
      residual = std::max(residual, std::abs(e.residual()));
      scale    = std::max(scale, e.kinetic + e.strain + e.dissipated);
    }
    worst[k] = residual / scale;
  }
  EXPECT_NEAR(worst[0] / worst[1], 4.0, 0.4);
  EXPECT_LT(worst[1], 1e-4);
}
