// Unit checks of the contact laws against their closed forms (docs/code-structure.md section 6),
// one contact at a time, no integrator.
#include "dem/contact_law_registry.h"
#include "dem/step_accuracy.h"
#include "dem/contact_laws.h"
#include "dem/initial_fill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace pdamp::dem;

namespace
{
  PairKinematics kinematics(double overlap, double R_star, double m_star, double v_n,
                            const Eigen::Vector3d& v_t)
  {
    PairKinematics k;
    k.overlap = overlap;
    k.v_n     = v_n;
    k.R_star  = R_star;
    k.m_star  = m_star;
    k.normal  = Eigen::Vector3d::UnitZ();
    k.v_t     = v_t;
    return k;
  }
} // namespace

TEST(DemContactLaw, OlsonElasticLimitIsHertzAtEveryStep)
{
  // E1 = 0, `exact` increment: eq. 11 increments telescope to F = 4/3 E* sqrt(R*) alpha^1.5 on
  // loading and unloading. Tolerance 1e-12 relative: round-off of about 100 summed increments.
  MaterialParameters m;
  m.E1              = 0.0;
  m.olson_increment = OlsonIncrement::exact;
  const OlsonLaw law(m, ContactKind::particle_particle, 1e-8);
  OlsonLaw::History h;
  const double E_star = m.E0 / (2.0 * (1.0 - m.poisson * m.poisson)), R = 0.4e-3;
  for (int k = 1; k <= 100; ++k)
  {
    const double alpha = 1e-7 * std::sin(3.14159 * k / 101.0);
    const double F     = law.force(kinematics(alpha, R, 1e-5, 0.0, Eigen::Vector3d::Zero()), h).normal;
    EXPECT_NEAR(F, 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(alpha, 1.5),
                1e-12 * 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(1e-7, 1.5));
  }
}

TEST(DemContactLaw, OlsonTensileClampAndRelaxation)
{
  // Fast unloading after loading: the relaxed branch F1 drives F0 + F1 negative before the
  // overlap is gone; F_N must then be exactly 0 (section 2). Step 0.1 tau1 keeps eq. 12's decay visible.
  MaterialParameters m;
  const double       dt = 0.2e-6;
  const OlsonLaw     law(m, ContactKind::particle_wall, dt);
  OlsonLaw::History  h;
  bool clamped = false;
  for (int k = 1; k <= 60; ++k)
  {
    const double alpha = k <= 30 ? 1e-8 * k : 1e-8 * (60 - k);
    const double F = law.force(kinematics(alpha, 0.4e-3, 1e-5, 0.0, Eigen::Vector3d::Zero()), h).normal;
    EXPECT_GE(F, 0.0);
    if (h.normal.F0 + h.normal.F1 < 0.0)
    {
      EXPECT_EQ(F, 0.0);
      clamped = true;
    }
  }
  EXPECT_TRUE(clamped);
}

TEST(DemContactLaw, CoulombSlidingCapAndDirection)
{
  // Eq. 13: |F_S| = mu |F_N| opposite to v_t, whatever |v_t|; exact up to round-off (1e-14 relative).
  MaterialParameters m;
  const CoulombSliding law(m, ContactKind::particle_particle, 1e-8);
  CoulombSliding::History h;
  const Eigen::Vector3d v_t(3e-3, -4e-3, 0.0);
  const Eigen::Vector3d F = law.force(kinematics(1e-8, 1e-3, 1e-5, 0.0, v_t), {2.0, 0.0}, h);
  EXPECT_NEAR(F.norm(), m.friction * 2.0, 1e-14);
  EXPECT_NEAR(F.normalized().dot(v_t.normalized()), -1.0, 1e-14);
  EXPECT_EQ(law.force(kinematics(1e-8, 1e-3, 1e-5, 0.0, Eigen::Vector3d::Zero()), {2.0, 0.0}, h).norm(), 0.0);
}

TEST(DemContactLaw, HertzTsujiMatchesPeersConstants)
{
  // peers/params.txt: E* = 113.6263736 GPa (E/(2(1-nu^2))), kn = 4/3 E* = 1.515018315e11 Pa,
  // alpha(0.8) = 0.1127041792; 8 G* = 1.871493213e11 Pa, eta_t/eta_n = 0.907485213.
  // Tolerance 1e-9 relative: the file prints 10 digits.
  MaterialParameters m;
  m.contact_law = "hertz-mindlin";
  EXPECT_NEAR(tsuji_alpha(0.8), 1.127041792e-01, 1e-9 * 0.1127);
  const EffectiveModuli em = effective_moduli(m, ContactKind::particle_particle);
  EXPECT_NEAR(m.youngs_modulus * em.E_scale, 1.136263736e+11, 1e-9 * 1.136e11);
  EXPECT_NEAR(8.0 * em.G_star, 1.871493213e+11, 1e-9 * 1.871e11);
  EXPECT_NEAR(std::sqrt(4.0 * em.G_star / (m.youngs_modulus * em.E_scale)), 9.074852130e-01, 1e-9);
  // Rigid wall (docs/design.md section 2): E* = E/(1-nu^2), twice the pair value; `pair` keeps
  // the pair value.
  EXPECT_DOUBLE_EQ(effective_moduli(m, ContactKind::particle_wall).E_scale, 2.0 * em.E_scale);
  m.wall_stiffness = WallStiffness::pair;
  EXPECT_DOUBLE_EQ(effective_moduli(m, ContactKind::particle_wall).E_scale, em.E_scale);

  // Force at a given overlap and approach speed: F = kn a d - alpha sqrt(m* kn a) v_n.
  const HertzTsujiNormal law(m, ContactKind::particle_particle, 1e-8);
  HertzTsujiNormal::History h;
  const double d = 2e-8, R = 0.3975e-3 / 2.0, ms = 1e-6, vn = -0.1;
  const double kna = 1.515018315e11 * std::sqrt(R * d);
  const NormalForce nf = law.force(kinematics(d, R, ms, vn, Eigen::Vector3d::Zero()), h);
  EXPECT_NEAR(nf.force, kna * d - 0.1127041792 * std::sqrt(ms * kna) * vn, 1e-8 * kna * d);
}

TEST(DemContactLaw, MindlinSpringThenCoulombLimit)
{
  // Small tangential motion: F_t = -kt xi - eta_t v_t with xi = v_t dt (first step); large: |F_t| = mu |F_N|
  // and the spring is reset so that it alone with damping gives the capped force (LAMMPS).
  MaterialParameters m;
  m.contact_law = "hertz-mindlin";
  const double dt = 1e-8, d = 1e-8, R = 0.4e-3;
  const HertzMindlinLaw law(m, ContactKind::particle_particle, dt);
  HertzMindlinLaw::History h;
  const Eigen::Vector3d v_t(1e-4, 0.0, 0.0);
  const ContactForce f1 = law.force(kinematics(d, R, 1e-5, 0.0, v_t), h);
  const EffectiveModuli em = effective_moduli(m, ContactKind::particle_particle);
  const double kt  = 8.0 * em.G_star * std::sqrt(R * d);
  const double eta = 0.9074852130 * tsuji_alpha(0.8) *
                     std::sqrt(1e-5 * 4.0 / 3.0 * m.youngs_modulus * em.E_scale * std::sqrt(R * d));
  // 1e-6 relative: x_gt is given to 10 digits above.
  EXPECT_NEAR(f1.tangential.x(), -kt * v_t.x() * dt - eta * v_t.x(), 1e-6 * kt * v_t.x() * dt);
  HertzMindlinLaw::History h2;
  const ContactForce f2 = law.force(kinematics(d, R, 1e-5, 0.0, Eigen::Vector3d(10.0, 0.0, 0.0)), h2);
  EXPECT_NEAR(f2.tangential.norm(), m.friction * std::abs(f2.normal), 1e-12 * std::abs(f2.normal));
}

TEST(DemContactLaw, CollisionTimeIsHertzFormula)
{
  // contact_time = 2.9432 alpha_max / v (Johnson 1985 sec. 11.4); 1e-4 relative: the constant's digits.
  MaterialParameters m;
  const OlsonLaw law(m, ContactKind::particle_wall, 1e-8);
  const double E = (m.E0 + m.E1) / (1.0 - m.poisson * m.poisson), R = 0.795e-3, mass = 1.6e-5;
  EXPECT_NEAR(law.collision_time(R, mass, 0.2), 2.9432 * hertz_max_overlap(E, R, mass, 0.2) / 0.2,
              1e-4 * law.collision_time(R, mass, 0.2));
}

TEST(DemContactLaw, RegistryBuildsEachLawAndRejectsUnknown)
{
  StepperSetup s;
  Particles    p;
  p.add(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.5e-3, 7900.0);
  for (const ContactLawEntry& e : contact_law_registry())
  {
    s.material.contact_law = e.name;
    EXPECT_NE(make_stepper(p, s), nullptr) << e.name;
  }
  EXPECT_EQ(std::string(contact_law_registry().front().name), "olson");
  s.material.contact_law = "dashpot";
  EXPECT_THROW(make_stepper(p, s), std::invalid_argument);
}

// Each row carries its own measured envelope (no law falls back on another's): a real error table
// is positive, below 1 (an error of the energy lost can exceed 100 % only unresolved, which the
// refusal below 3 steps per contact covers) and falls with the steps (more steps never resolve
// an impact worse in the worst case, docs/speed-accuracy/impacts.md).
TEST(DemContactLaw, EveryRegisteredLawHasItsOwnFallingStepEnvelope)
{
  MaterialParameters m;
  for (const ContactLawEntry& e : contact_law_registry())
  {
    ASSERT_NE(e.step_envelope, nullptr) << e.name;
    m.contact_law                 = e.name;
    const StepEnvelope& envelope = e.step_envelope(m);
    for (std::size_t k = 0; k < envelope.error.size(); ++k)
    {
      EXPECT_GT(envelope.error[k], 0.0) << e.name << " at " << envelope_steps[k] << " steps";
      EXPECT_LT(envelope.error[k], 1.0) << e.name << " at " << envelope_steps[k] << " steps";
      if (k > 0)
      {
        EXPECT_LT(envelope.error[k], envelope.error[k - 1]) << e.name << " at " << envelope_steps[k] << " steps";
      }
    }
    // The prediction reads the row's table (times its margin) at a tabulated step.
    EXPECT_NEAR(predicted_impact_error(m, envelope_steps[8]), 1.25 * envelope.error[8], 1e-12) << e.name; // round-off of log/pow
  }
  const StepEnvelope& olson_midpoint = olson_step_envelope(m);
  m.olson_increment                  = OlsonIncrement::exact;
  EXPECT_NE(&olson_step_envelope(m), &olson_midpoint); // olson's envelope follows its increment
}
