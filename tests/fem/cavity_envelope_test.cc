// The cavity's attachment receptance (fem/structure.h) and the envelope of its motion over a
// carried fill (fem/cavity_envelope.h): the drive's row is the tip receptance, the wrench matrix
// is reciprocal, and the envelope is the resonance peak of the loaded structure where a carried
// mass puts the drive on resonance, against a fine scan of the structure's own loaded solves.
#include "fem/cavity_envelope.h"
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace pdamp::fem;

namespace
{
  constexpr double two_pi = 6.283185307179586;

  StructureInputs scene(const std::string& model)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.structure.modes = 4;
    return c;
  }
} // namespace

TEST(CavityEnvelope, TheDrivesRowIsTheTipReceptanceAndTheWrenchMatrixIsReciprocal)
{
  // Both from the same dense solve (LU of a 40 x 40 complex matrix): equal to round-off, and the
  // symmetric M, C, K give a symmetric receptance to ~1e-12 of its largest entry.
  for (const std::string model : {"lumped", "eb", "eb-modal"})
  {
    const auto s = make_structure(scene(model));
    for (const double f : {20.0, 37.5, 38.06, 45.0})
    {
      const AttachmentReceptance r = s->attachment_receptance(f);
      EXPECT_LT(std::abs(r.drive(2) - s->tip_receptance(f)), 1e-12 * std::abs(r.drive(2))) << model << " " << f;
      const double top = r.wrench.cwiseAbs().maxCoeff();
      EXPECT_LT((r.wrench - r.wrench.transpose()).cwiseAbs().maxCoeff(), 1e-10 * top) << model << " " << f;
    }
  }
}

TEST(CavityEnvelope, IsTheLoadedResonancePeakBetweenTheEmptyAndTheLoadedResonance)
{
  // The 64 fill's 1.06 g carried at the cavity centre: at 37.8 Hz (between the empty beam's
  // 38.06 and the loaded 37.5 Hz) one carried mass tunes the drive onto resonance. Against a scan
  // of 401 carried masses through the structure's own steady start with a carried mass
  // (start_from_equilibrium: the full dynamic stiffness solved with m A_t^T A_t added, the
  // cavity's motion read back at t = 0): the same peak to 1e-4 (the scan's step, 2.7 mg, across a
  // peak ~0.3 g wide: (2.7 / 300)^2), and not below the scan (the same function's maximum).
  const double m_fill = 1.064e-3, F = 3.5e-3, f = 37.8, omega = two_pi * f;
  for (const std::string model : {"lumped", "eb"})
  {
    const auto           s = make_structure(scene(model));
    const CavityEnvelope e = cavity_motion_envelope(s->attachment_receptance(f), f, F, m_fill, 0.0, 0.0);
    const Eigen::Vector3d rest = s->attachment_motion().position_world;
    s->set_drive(HarmonicDrive{F, f});
    double scan = 0.0;
    for (int k = 0; k <= 400; ++k)
    {
      s->start_from_equilibrium(true, m_fill * k / 400.0);
      // x(t) = Im(X e^{i omega t}): x(0) = Im X, v(0) = omega Re X.
      const pdamp::CavityMotion m = s->attachment_motion();
      const Eigen::Vector3d     re = m.velocity_world / omega, im = m.position_world - rest;
      scan = std::max(scan, omega * std::sqrt(re.squaredNorm() + im.squaredNorm()));
    }
    EXPECT_NEAR(e.speed / scan, 1.0, 1e-4) << model;
    EXPECT_GE(e.speed, scan * (1.0 - 1e-9)) << model;
    EXPECT_GT(e.carried_mass, 0.0) << model;
    EXPECT_LT(e.carried_mass, m_fill) << model;
    EXPECT_DOUBLE_EQ(e.amplitude, e.speed / omega);
    // A carried body with the rigid fill's rotary inertia (fem/tip_body.h) moves the peak little.
    const double j = (6.68e-3 * 6.68e-3 + 9.45e-3 * 9.45e-3) / 12.0;
    EXPECT_NEAR(cavity_motion_envelope(s->attachment_receptance(f), f, F, m_fill, 0.0, j).speed / e.speed, 1.0, 1e-3)
      << model;
    // Above both resonances the empty cavity moves most (mass moves the resonance away), below
    // both the whole fill riding along (it moves the resonance nearer).
    EXPECT_EQ(cavity_motion_envelope(s->attachment_receptance(45.0), 45.0, F, m_fill, 0.0, 0.0).carried_mass, 0.0)
      << model;
    EXPECT_DOUBLE_EQ(cavity_motion_envelope(s->attachment_receptance(30.0), 30.0, F, m_fill, 0.0, 0.0).carried_mass,
                     m_fill)
      << model;
  }
  // The lever adds the wall points' share of the rotation: the beam's slope at the tip is 4.6
  // rad per m of its deflection near mode 1, 2.7 % of the centre's speed at the paper's cavity
  // corners, 5.8 mm out.
  const auto           beam  = make_structure(scene("eb-modal"));
  const double         plain = cavity_motion_envelope(beam->attachment_receptance(f), f, F, m_fill, 0.0, 0.0).speed;
  const double         lever = cavity_motion_envelope(beam->attachment_receptance(f), f, F, m_fill, 5.8e-3, 0.0).speed;
  EXPECT_GT(lever / plain, 1.01);
  EXPECT_LT(lever / plain, 1.05);
}
