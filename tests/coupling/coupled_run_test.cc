// The coupled structure + damper against closed forms and conservation laws: the
// linear response against the model's exact FRF, the added-mass resonance against the tip-mass
// frequency equation, a sphere resting on the floor as added mass, and the momentum and energy
// balances of a bouncing fill.
#include "core/constants.h"
#include "coupling/fill_settling.h"
#include "coupling/frequency_point.h"
#include "dem/contact_law_registry.h"
#include "dem/initial_fill.h"
#include "fem/drive_calibration.h"
#include "fem/structure_factory.h"
#include "fem/tip_body.h"
#include "tests/support/cantilever_closed_forms.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <complex>

using namespace pdamp;
using pdamp::pi;

namespace
{

  fem::StructureInputs scene(const std::string& model, const unsigned int elements)
  {
    fem::StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.structure.modes = 4;
    c.beam.elements   = elements;
    return c;
  }

  coupling::PointSetup linear_setup(const double force, const double frequency)
  {
    coupling::PointSetup s;
    s.drive           = fem::HarmonicDrive{force, frequency};
    s.steady.min_time = 10.0; // five decay times of a start transient from rest (coupling/parameters.h)
    s.steady.max_time = 40.0;
    return s;
  }

  // One sphere of diameter d resting on the floor of the cavity at the structure's rest pose.
  std::unique_ptr<dem::DemStepper> resting_sphere(const fem::Structure& s, const double d, const double dt)
  {
    dem::StepperSetup setup;
    setup.dt     = dt;
    setup.motion = s.attachment_motion();
    dem::Particles p;
    // Centre a radius above the floor (z = -height/2 in the cavity frame), in the world frame.
    const Eigen::Vector3d local(0.0, 0.0, -0.5 * setup.inside_size.z() + 0.5 * d);
    p.add(setup.motion.rotation_world * local + setup.motion.position_world, Eigen::Vector3d::Zero(), 0.5 * d,
          setup.material.density);
    return dem::make_stepper(std::move(p), setup);
  }
} // namespace

// Without particles the coupled run is the structure alone: its steady first-harmonic
// amplitude and phase must equal F |H(f)| and arg H of the model's exact receptance. From the
// steady start (the default) the only error is central differences' period shift
// (w Dt)^2/24 = 1e-6 at w Dt = 0.005 (frequency_point.cc), 1/2000 of the half-power bandwidth
// zeta = 2e-3, so amplitude and phase are within 1e-3, the standard error is below 1e-6 (the
// start is the continuous model's steady state, which the scheme's differs from by
// O((w Dt)^2) ~ 1e-6: a tiny transient; measured 2.5e-8), and the point stops at the first check after time/min. The paper's processing,
// RMS(acceleration) sqrt 2 / Omega^2, gives the same amplitude there (1e-3: the partial
// sample of the record). From rest the start transient (decay time 2.1 s) approaches the steady
// amplitude monotonically at resonance, a deterministic drift whose last part the record cannot
// show: the detector must still stop before time/max with a standard error below 1e-3 and the
// exact amplitude within max(1e-3, 2 standard errors) (measured 1.09e-3 off at resonance with
// a 0.95e-3 standard error). The ledger closes to the scheme's O(dt^2) residual (fem
// explicit_stepping_test.cc): below 1e-4 of the drive's work.
TEST(CoupledRun, LinearPointsMatchExactFrequencyResponse)
{
  for (const auto start : {coupling::PointStart::steady, coupling::PointStart::rest})
    for (const std::string model : {"lumped", "eb", "eb-modal"})
    {
      const auto   c     = scene(model, 10);
      const double force = fem::calibrated_tip_force(c.beam, c.cavity);
      for (const double f : {34.0, 38.0557, 41.0})
      {
        auto structure = fem::make_structure(c);
        auto setup     = linear_setup(force, f);
        setup.start    = start;
        const std::string where = model + " at " + std::to_string(f) + " Hz from " + option_keyword(start);
        // The DEM step is the structure's base step here: 0.5 us as in a coupled run, below the
        // 10-element EB's stable step of 5.9 us.
        const auto r = coupling::run_frequency_point(*structure, nullptr, setup);
        const std::complex<double> h = structure->tip_receptance(f);
        const double exact = force * std::abs(h);
        EXPECT_TRUE(r.converged) << where;
        EXPECT_LT(r.simulated_time_s, setup.steady.max_time) << where;
        EXPECT_LE(r.tip_amplitude_stderr_m, 1e-3 * r.tip_amplitude_m) << where;
        EXPECT_LT(std::abs(r.total.residual()), 1e-4 * std::abs(r.total.drive_work)) << where;
        if (start == coupling::PointStart::steady)
        {
          EXPECT_LT(r.simulated_time_s, setup.steady.min_time + 1.0 / f + 1e-9) << where;
          EXPECT_LT(r.tip_amplitude_stderr_m, 1e-6 * r.tip_amplitude_m) << where;
          EXPECT_NEAR(r.tip_amplitude_m / exact, 1.0, 1e-3) << where;
          EXPECT_NEAR(r.tip_phase_rad, std::arg(h), 1e-3) << where;
          EXPECT_NEAR(r.tip_amplitude_accel_m / r.tip_amplitude_m, 1.0, 1e-3) << where;
        }
        else
          EXPECT_LE(std::abs(r.tip_amplitude_m - exact), std::max(1e-3 * exact, 2.0 * r.tip_amplitude_stderr_m))
            << where;
      }
    }
}

// Continuation: one structure swept up and then down through the resonance, each point starting
// from the state the last one left with the drive's phase running on, must give the fresh
// points' amplitude and phase (a linear model has one steady state) to 1e-3. The start
// transient of a continued point is the difference of two neighbouring steady states; the
// detector waits it out (tolerance 1e-4 here, so the transient left is below the 1e-3 asked).
// Before the drive was phase-continuous, each new point began with a phase jump of
// 2 pi frac(f T0) and the reported phase was off by Omega T0 mod 2 pi.
TEST(CoupledRun, ContinuationSweepMatchesFreshPoints)
{
  const auto   c     = scene("lumped", 10);
  const double force = fem::calibrated_tip_force(c.beam, c.cavity);
  const std::vector<double> up = {37.8, 38.0, 38.1, 38.3};
  std::vector<coupling::PointResult> fresh;
  for (const double f : up)
  {
    auto structure = fem::make_structure(c);
    fresh.push_back(coupling::run_frequency_point(*structure, nullptr, linear_setup(force, f)));
  }
  auto structure = fem::make_structure(c);
  std::vector<double> order = up;
  order.insert(order.end(), up.rbegin() + 1, up.rend()); // up, then back down
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    auto setup             = linear_setup(force, order[k]);
    setup.start            = k == 0 ? coupling::PointStart::steady : coupling::PointStart::continued;
    setup.steady.tolerance = 1e-4;
    setup.steady.min_time  = 1.0;
    setup.steady.max_time  = 80.0;
    const auto r = coupling::run_frequency_point(*structure, nullptr, setup);
    const auto i = static_cast<std::size_t>(std::find(up.begin(), up.end(), order[k]) - up.begin());
    EXPECT_TRUE(r.converged) << order[k] << " Hz, point " << k;
    EXPECT_NEAR(r.tip_amplitude_m / fresh[i].tip_amplitude_m, 1.0, 1e-3) << order[k] << " Hz, point " << k;
    EXPECT_NEAR(r.tip_phase_rad, fresh[i].tip_phase_rad, 1e-3) << order[k] << " Hz, point " << k;
  }
}

// The added-mass case (the fill's mass carried rigidly, fem::StructureInputs::added_mass) on the
// EB beam with the cavity centre over the tip node (no setback): a tip mass M = cavity + fill
// with rotary inertia J + M e^2 about the node (fem/tip_body.h). The response peak, located by a
// parabola through three steady points 0.1 % apart, must sit at the displacement resonance
// f1 sqrt(1 - 2 zeta^2) of the frequency equation's first root. Budget: the 10-element mesh
// error of f1 (< 1e-6), the parabola's error for a resonance of half-bandwidth zeta f1 sampled
// at +-zeta/2 (~1e-5 f1, from the curve's asymmetry), and the 1e-3 amplitude error of each point
// moving the vertex by ~1e-3 x spacing^2 / (peak width)^2 x spacing: 5e-5 relative bounds all.
TEST(CoupledRun, AddedMassResonanceIsTheTipMassFrequency)
{
  auto c           = scene("eb", 10);
  c.cavity.setback = 0.0;
  c.added_mass     = 64 * 7900.0 * pi / 6.0 * std::pow(1.59e-3, 3); // the 64-sphere fill
  const fem::TipBody body = fem::cavity_tip_body(c.beam, c.cavity, c.added_mass);
  const double       rho_a_l = c.beam.density * c.beam.width * c.beam.thickness * c.beam.length;
  const double       mu      = body.mass / rho_a_l;
  const double       j       = (body.rotary_inertia + body.mass * body.height * body.height) /
                   (rho_a_l * c.beam.length * c.beam.length);
  const double lambda = test::roots([&](double x) { return test::tip_mass_determinant(x, mu, j); }, 0.5, 3.0, 1).at(0);
  const double ei     = c.beam.youngs_modulus * c.beam.width * std::pow(c.beam.thickness, 3) / 12.0;
  const double f1     = lambda * lambda / (2.0 * pi * c.beam.length * c.beam.length) * std::sqrt(ei * c.beam.length / rho_a_l);
  const double zeta   = c.beam.damping_ratio;
  const double f_peak = f1 * std::sqrt(1.0 - 2.0 * zeta * zeta);

  const double force = fem::calibrated_tip_force(c.beam, c.cavity);
  double       a[3];
  const double step = 1e-3 * f_peak;
  for (int k = 0; k < 3; ++k)
  {
    auto       structure = fem::make_structure(c);
    auto       setup     = linear_setup(force, f_peak + (k - 1) * step);
    setup.steady.min_time = 20.0; // at resonance the transient decays as exp(-zeta w t), 2.1 s
    a[k] = coupling::run_frequency_point(*structure, nullptr, setup).tip_amplitude_m;
  }
  const double vertex = f_peak + step * 0.5 * (a[0] - a[2]) / (a[0] - 2.0 * a[1] + a[2]);
  EXPECT_NEAR(vertex / f_peak, 1.0, 5e-5) << "peak " << vertex << " Hz, tip-mass equation " << f_peak << " Hz";
}

// One 6.35 mm sphere resting on the cavity floor, driven far below 1 g (0.05 g: the floor
// never pulls away), rides along as a rigid mass: the coupled run must give the added-mass
// model's answer (same damping: the empty cavity's). The Hertz contact is a spring whose
// frequency (~ 1/contact time, 60 kHz) is 1500 x the drive's, so its compliance changes the
// amplitude by (f/f_c)^2 ~ 4e-7; the added-mass body also gives the fill a box's rotary
// inertia the sphere lacks (fem steady_start_test: 0.19 % near resonance, less off it); 2e-3
// relative bounds both off resonance. The settled sphere starts at rest (kinetic energy below
// 1e-6 m g d) and the steady start puts it in the ride-along state; the contact rings a little
// at the start (the carried fill's inertia reaches the structure through the contact from the
// first step), so the point needs a few seconds to meet the 1e-3 standard error.
TEST(CoupledRun, RestingSphereActsAsAddedMass)
{
  const double d = 6.35e-3, f = 36.0, force = 2e-4;
  auto         c = scene("lumped", 10);
  auto         coupled_structure = fem::make_structure(c);
  auto         sphere            = resting_sphere(*coupled_structure, d, 0.5e-6);
  const double m_sphere          = sphere->particles().mass(0);

  const coupling::SettleReport settled = coupling::settle_fill(*coupled_structure, *sphere, coupling::FillSettling{});
  EXPECT_TRUE(settled.at_rest) << settled.kinetic_energy_j << " J after " << settled.time_s << " s";
  auto setup            = linear_setup(force, f);
  setup.steady.min_time = 2.0;
  const auto coupled = coupling::run_frequency_point(*coupled_structure, sphere.get(), setup);
  EXPECT_TRUE(coupled.converged);

  c.added_mass  = m_sphere;
  auto rigid    = fem::make_structure(c);
  const auto r  = coupling::run_frequency_point(*rigid, nullptr, linear_setup(force, f));
  const double g_level = r.tip_amplitude_m * std::pow(2.0 * pi * f, 2) / 9.81;
  ASSERT_LT(g_level, 0.1) << "the drive must stay well below 1 g";
  EXPECT_NEAR(coupled.tip_amplitude_m / r.tip_amplitude_m, 1.0, 2e-3);
  EXPECT_NEAR(coupled.tip_phase_rad, r.tip_phase_rad, 2e-3);
}

// A fill of 64 x 1.59 mm spheres bouncing at the 400mV level near resonance: (1) the impulse of
// the particles' force on the cavity equals minus their change of momentum plus the impulse of
// their weight (velocity Verlet updates momentum exactly by the forces it applies, so only
// rounding remains: 1e-9 of the weight's impulse); (2) the energy ledger closes: residual below
// 1e-3 of the energy dissipated (the coupling's acceptance bound, coupling/README.md), with
// one DEM step per structure step.
TEST(CoupledRun, BouncingFillConservesMomentumAndEnergy)
{
  auto c     = scene("lumped", 10);
  auto s     = fem::make_structure(c);
  const double force = fem::level_tip_force("400mV", 0.0, fem::calibrated_tip_force(c.beam, c.cavity));

  dem::ParticlesParameters pp;
  pp.count    = 64;
  pp.diameter = 1.59e-3;
  dem::StepperSetup setup;
  setup.motion = s->attachment_motion();
  dem::Particles fill = dem::random_fill(pp, setup.material, setup.inside_size);
  for (auto& x : fill.position_world)
    x = setup.motion.rotation_world * x + setup.motion.position_world;
  auto dem = dem::make_stepper(std::move(fill), setup);
  for (int k = 0; k < 20000; ++k) // 10 ms of settling at rest
    dem->step(setup.motion);

  const auto momentum = [&] {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    const auto&     q = dem->particles();
    for (std::uint32_t i = 0; i < q.size(); ++i)
      p += q.mass(i) * q.velocity_world[i];
    return p;
  };
  double total_mass = 0.0;
  for (std::uint32_t i = 0; i < dem->particles().size(); ++i)
    total_mass += dem->particles().mass(i);

  const Eigen::Vector3d p0 = momentum();
  const Eigen::Vector3d f0 = dem->wrench().force_world;
  s->set_drive(fem::HarmonicDrive{force, 37.5});
  coupling::CoupledStepper coupled(*s, dem.get(), setup.dt, 0);
  ASSERT_EQ(coupled.substeps(), 1u);
  const int n = 400000; // 0.2 s, 7.5 cycles: the fill is lifted off the floor
  for (int k = 0; k < n; ++k)
    coupled.step();
  const double          t      = coupled.time();
  const Eigen::Vector3d weight = total_mass * Eigen::Vector3d(0.0, 0.0, -9.81) * t;
  // Newton: dp = (force of the walls) + weight, and the walls' force is minus the impulse on the
  // cavity. Velocity Verlet's trapezoid sum dt (F_0/2 + F_1 + ... + F_n/2) differs from the
  // impulse dt (F_1 + ... + F_n) by the end terms dt/2 (F_0 - F_n).
  const Eigen::Vector3d ends    = 0.5 * setup.dt * (dem->wrench().force_world - f0);
  const Eigen::Vector3d balance = (momentum() - p0) - (-coupled.impulse() + ends + weight);
  EXPECT_LT(balance.norm(), 1e-9 * weight.norm()) << balance.transpose();

  const coupling::CoupledEnergies e = coupled.energies();
  ASSERT_GT(e.dissipated_normal + e.dissipated_friction_pp + e.dissipated_friction_pw, 0.0);
  EXPECT_LT(std::abs(e.residual()), 1e-3 * e.dissipated()) << "residual " << e.residual() << " J of " << e.dissipated();
}

// The walls move with each DEM step's mean velocity (c_{n+1} - c_n) / dt, the half-step
// velocity the particles have in that step's contacts and the one the ledger's wall work
// uses. Before, the structure's predicted full-step velocity v_n + dt a_n was handed over: off
// by dt/2 a, 6e-5 of the velocity amplitude at 38 Hz and 0.5 us. Checked on a driven beam
// (translation and rotation, an empty cavity so that nothing else moves) to 1e-9 of the
// amplitudes: the secant is formed from the same numbers, rounding only.
TEST(CoupledRun, WallsMoveWithTheStepsMeanVelocity)
{
  for (const std::string model : {"lumped", "eb"})
  {
    auto s = fem::make_structure(scene(model, 10));
    s->set_drive(fem::HarmonicDrive{2e-3, 38.0});
    s->start_from_equilibrium(true, 0.0);
    dem::StepperSetup setup;
    setup.motion = s->attachment_motion();
    auto                     empty = dem::make_stepper(dem::Particles{}, setup);
    coupling::CoupledStepper coupled(*s, empty.get(), setup.dt, 0);
    const double             v_amplitude = s->attachment_motion().velocity_world.norm();
    double                   worst_v = 0.0, worst_w = 0.0, w_amplitude = 0.0;
    for (int k = 0; k < 20000; ++k)
    {
      const CavityMotion before = s->attachment_motion();
      coupled.step();
      const CavityMotion after = s->attachment_motion();
      const CavityMotion wall  = empty->cavity().motion();
      const Eigen::Vector3d secant = (after.position_world - before.position_world) / setup.dt;
      worst_v = std::max(worst_v, (wall.velocity_world - secant).norm());
      const Eigen::AngleAxisd turn(after.rotation_world * before.rotation_world.transpose());
      worst_w     = std::max(worst_w, (wall.angular_velocity_world - turn.angle() * turn.axis() / setup.dt).norm());
      w_amplitude = std::max(w_amplitude, after.angular_velocity_world.norm());
    }
    EXPECT_LT(worst_v, 1e-9 * v_amplitude) << model;
    EXPECT_LE(worst_w, 1e-6 * w_amplitude + 1e-300) << model;
  }
}
