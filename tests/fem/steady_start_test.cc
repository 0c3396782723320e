// The start of a frequency point (docs/design.md section 5): static equilibrium under a held
// wrench, the steady harmonic start with a carried mass, the phase-continuous drive, and the
// empty cavity's damping kept when a rigid mass is added.
#include "core/constants.h"
#include "fem/beam_model.h"
#include "fem/linear_structure.h"
#include "fem/structure_factory.h"
#include "fem/tip_body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

using namespace pdamp::fem;
using pdamp::two_pi;

namespace
{
  StructureInputs scene(const std::string& model, const double added_mass = 0.0, const unsigned int modes = 4)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.structure.modes = modes;
    c.beam.elements   = 10;
    c.added_mass      = added_mass;
    return c;
  }

  // The paper's 6.35 mm steel sphere, the fill of every damper case [kg].
  constexpr double fill_mass = 7800.0 * 4.0 / 3.0 * pdamp::pi * 0.003175 * 0.003175 * 0.003175;

  // The weight of that fill on the cavity floor, with the moment of a fill resting off centre.
  pdamp::CavityWrench fill_weight()
  {
    pdamp::CavityWrench w;
    w.force_world.z()  = -9.81 * fill_mass;
    w.moment_world.y() = 1e-3 * w.force_world.z();
    return w;
  }
} // namespace

// A rigid fill adds mass, not damping: the added-mass case keeps the empty cavity's damping
// matrix (the paper kept its tuned c), as every particle run does; a modal ratio imposed on the
// loaded modes would give sqrt(1 + m_f / m_eq) = 1.0137 times the damping.
// Lumped: c equal to rounding, m_eq + m. EB: the same C on the same unknowns. EB modal with all
// 2N modes, the body carried on the empty modes (fem/carried_body.h), is the EB model in other
// coordinates: the receptances agree to rounding. The carried body fills the modal mass matrix,
// whose solve rounds at eps (omega_max / omega_1)^2 = 1.1e-16 x 2.0e6 = 2.2e-10, amplified up
// to the Q = 250 of the resonance nearby: 6e-8 bounds it (measured 7e-9 at 37.5 Hz).
TEST(FemSteadyStart, AddedMassKeepsTheEmptyCavityDamping)
{
  const LinearSystem lumped_empty = build_system(scene("lumped"));
  const LinearSystem lumped_full  = build_system(scene("lumped", fill_mass));
  EXPECT_NEAR(lumped_full.mass(0, 0), lumped_empty.mass(0, 0) + fill_mass, 1e-15 * lumped_full.mass(0, 0));
  EXPECT_NEAR(lumped_full.damping(0, 0) / lumped_empty.damping(0, 0), 1.0, 1e-12);

  const LinearSystem eb_empty = build_system(scene("eb"));
  const LinearSystem eb_full  = build_system(scene("eb", fill_mass));
  EXPECT_LE((eb_full.damping - eb_empty.damping).norm(), 1e-12 * eb_empty.damping.norm());

  const auto eb    = make_structure(scene("eb", fill_mass));
  const auto modal = make_structure(scene("eb-modal", fill_mass, 20));
  for (const double f : {20.0, 37.5, 37.9, 38.3, 230.0})
    EXPECT_NEAR(std::abs(modal->tip_receptance(f) / eb->tip_receptance(f) - 1.0), 0.0, 6e-8) << f << " Hz";
}

// Static equilibrium: with a held wrench and no drive, a start from equilibrium does not move
// (the wrench is not a step load). Before, the fill's weight rang the structure at f1 with
// ~4.7 um at the tip; now the tip stays at the static deflection to 1e-9 relative over 2000
// steps (rounding of the recursion only), and that deflection is F_z / k_eq for the lumped model.
TEST(FemSteadyStart, StartsInStaticEquilibriumUnderTheHeldWrench)
{
  for (const std::string model : {"lumped", "eb", "eb-modal"})
  {
    const auto s = make_structure(scene(model));
    s->apply_wrench(fill_weight());
    s->start_from_equilibrium(false, 0.0);
    const double u0 = s->tip_displacement();
    EXPECT_LT(u0, 0.0) << model;
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
      s->step(5e-6); // below the EB's stable step 5.9e-6 s
      worst = std::max(worst, std::abs(s->tip_displacement() - u0));
    }
    EXPECT_LT(worst, 1e-9 * std::abs(u0)) << model;
  }
  const LinearSystem l = build_system(scene("lumped"));
  const auto         s = make_structure(scene("lumped"));
  s->apply_wrench(fill_weight());
  s->start_from_equilibrium(false, 0.0);
  EXPECT_NEAR(s->tip_displacement() / (fill_weight().force_world.z() / l.stiffness(0, 0)), 1.0, 1e-12);
}

// The steady harmonic start is the linear model's steady state: driven from it, the tip follows
// u_s + F |H| sin(Omega t + arg H) with no start transient. The error left is central
// differences' own phase error, (Omega dt)^2 / 24 per radian over 2 s (76 cycles at 38 Hz,
// Omega dt = 2.4e-3): 2.4e-7 x 480 rad = 1.1e-4 of the amplitude; from rest the transient
// would be of the amplitude itself. The carried mass lowers the resonance: at the empty beam's
// peak the loaded start is a different state (checked to differ by more than 1 %).
TEST(FemSteadyStart, SteadyHarmonicStartHasNoTransient)
{
  for (const std::string model : {"lumped", "eb-modal"})
  {
    const auto   s = make_structure(scene(model));
    const double F = 1e-3, f = 37.9, omega = two_pi * f, dt = 1e-5;
    s->set_drive(HarmonicDrive{F, f});
    s->apply_wrench(fill_weight());
    s->start_from_equilibrium(true, 0.0);
    const auto                 rest = make_structure(scene(model));
    const std::complex<double> H    = s->tip_receptance(f);
    rest->apply_wrench(fill_weight());
    rest->start_from_equilibrium(false, 0.0);
    const double u_static = rest->tip_displacement();
    double       worst    = 0.0;
    for (int i = 1; i <= 200000; ++i)
    {
      s->step(dt);
      const double exact = u_static + F * std::abs(H) * std::sin(omega * s->time() + std::arg(H));
      worst              = std::max(worst, std::abs(s->tip_displacement() - exact));
    }
    EXPECT_LT(worst, 2e-4 * F * std::abs(H)) << model;

    const auto loaded = make_structure(scene(model));
    loaded->set_drive(HarmonicDrive{F, f});
    loaded->start_from_equilibrium(true, fill_mass);
    const auto empty = make_structure(scene(model));
    empty->set_drive(HarmonicDrive{F, f});
    empty->start_from_equilibrium(true, 0.0);
    EXPECT_GT(std::abs(loaded->tip_displacement() - empty->tip_displacement()), 1e-2 * F * std::abs(H)) << model;
  }
}

// With the carried mass, the start is the steady state of the model that carries the fill as a
// rigid tip mass with the same damping and drive (the particle run's: the empty cavity's), when
// neither gives the fill a rotary inertia: tip state at t = 0 equal to 1e-9 (two LU solves),
// (the accelerations differ: the carried structure's a(0) leaves out the fill's inertia, which
// in a coupled run the particles' contact forces supply from the first step), and driving that
// model from it gives no transient (bound as above, dt 5e-6 under the EB's
// stable step 5.9e-6). The case's added-mass body also gives the fill the rotary inertia of
// a box (tip_body.h), which the carried point mass has not: measured 0.19 % at 37.6 Hz.
TEST(FemSteadyStart, CarriedMassStartIsTheAddedMassSteadyState)
{
  BeamParameters beam;
  beam.elements = 10;
  const CavityParameters cavity;
  const BeamModel empty  = build_beam_model(beam, cavity_tip_body(beam, cavity, 0.0, false), beam.mass_matrix, 0.0254);
  const BeamModel loaded = build_beam_model(beam, cavity_tip_body(beam, cavity, fill_mass, false), beam.mass_matrix, 0.0254);
  LinearSystem    rigid  = loaded.system;
  rigid.damping          = empty.system.damping;
  rigid.drive            = empty.system.drive;
  LinearStructure carried(empty.system), added(rigid);
  const double F = 1e-3, f = 37.6, omega = two_pi * f, dt = 5e-6;
  carried.set_drive(HarmonicDrive{F, f});
  carried.start_from_equilibrium(true, fill_mass);
  added.set_drive(HarmonicDrive{F, f});
  added.start_from_equilibrium(true, 0.0);
  EXPECT_NEAR(carried.tip_displacement() / added.tip_displacement(), 1.0, 1e-9);
  const std::complex<double> H     = added.tip_receptance(f);
  double                     worst = 0.0;
  for (int i = 1; i <= 400000; ++i)
  {
    added.step(dt);
    worst = std::max(worst, std::abs(added.tip_displacement() - F * std::abs(H) * std::sin(omega * added.time() + std::arg(H))));
  }
  EXPECT_LT(worst, 2e-4 * F * std::abs(H));
}

// Phase-continuous drive: a change of frequency keeps the phase, so the drive force has no
// jump. A phase of 2 pi f t of the absolute time would jump by 2 pi frac(f_new T0)
// (292 degrees at 37.0 -> 37.1 Hz after 8.1 s).
TEST(FemSteadyStart, DrivePhaseRunsOnThroughAChangeOfFrequency)
{
  const auto s = make_structure(scene("lumped"));
  s->set_drive(HarmonicDrive{1e-3, 37.0});
  s->start_from_equilibrium(true, 0.0);
  EXPECT_EQ(s->drive_phase(), 0.0);
  for (int i = 0; i < 81000; ++i)
    s->step(1e-4);
  const double before = s->drive_phase();
  EXPECT_NEAR(before, two_pi * 37.0 * s->time(), 1e-9);
  s->set_drive(HarmonicDrive{1e-3, 37.1});
  const double after = s->drive_phase();
  EXPECT_NEAR(std::sin(after), std::sin(before), 1e-12);
  EXPECT_NEAR(std::cos(after), std::cos(before), 1e-12);
  const double t0 = s->time();
  for (int i = 0; i < 1000; ++i)
    s->step(1e-4);
  EXPECT_NEAR(s->drive_phase() - after, two_pi * 37.1 * (s->time() - t0), 1e-9);
}
