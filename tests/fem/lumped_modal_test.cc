// Lumped model = EB modal K = 1, and EB full vs EB modal with K modes.
#include "fem/beam_model.h"
#include "fem/linear_structure.h"
#include "fem/modal_reduction.h"
#include "fem/structure_factory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace pdamp::fem;

namespace
{
  StructureInputs scene(const std::string& model, unsigned int modes = 4, unsigned int elements = 20)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.structure.modes = modes;
    c.beam.elements   = elements;
    return c;
  }

  // Drive, then a particle-like wrench in z with an x force and a y moment that the lumped model
  // ignores by construction (it has no rotation), so only z is used when both must agree.
  void run_steps(Structure& s, double dt, int n, bool full_wrench)
  {
    s.set_drive(HarmonicDrive{1e-3, 37.0});
    for (int i = 0; i < n; ++i)
    {
      pdamp::CavityWrench w;
      w.force_world.z() = 1e-3 * std::cos(0.01 * i);
      if (full_wrench)
      {
        w.force_world.x()  = 5e-4 * std::sin(0.02 * i);
        w.moment_world.y() = 2e-6 * std::cos(0.03 * i);
      }
      s.apply_wrench(w);
      s.step(dt);
    }
  }
} // namespace

// K = 1 on the EB beam is the lumped model written in the modal coordinate eta = x / phi_c
// (beam_model.h), so frequency, stable step, receptance and a driven time history agree to
// rounding: relative 1e-12 for single quantities, 1e-10 after 20000 steps (rounding of two
// different recursions accumulates linearly, ~1e-16 x 2e4 x amplification near resonance).
TEST(FemLumpedModal, LumpedEqualsEbModalK1)
{
  const auto lumped = make_structure(scene("lumped"));
  const auto modal  = make_structure(scene("eb-modal", 1));
  EXPECT_EQ(lumped->n_unknowns(), 1u);
  EXPECT_NEAR(lumped->stable_step() / modal->stable_step(), 1.0, 1e-12);
  const ModesReport ml = describe_modes(scene("lumped"));
  const ModesReport mm = describe_modes(scene("eb-modal", 1));
  EXPECT_NEAR(ml.modes.omega[0] / mm.modes.omega[0], 1.0, 1e-12);
  EXPECT_NEAR(ml.modes.modal_masses()[0] / mm.modes.modal_masses()[0], 1.0, 1e-12);
  for (const double f : {10.0, 37.0, 38.2, 38.5, 45.0, 120.0})
  {
    const std::complex<double> hl = lumped->tip_receptance(f), hm = modal->tip_receptance(f);
    EXPECT_NEAR(std::abs(hl - hm) / std::abs(hl), 0.0, 1e-12) << f << " Hz";
  }
  const double dt = 1e-4;
  run_steps(*lumped, dt, 20000, false);
  run_steps(*modal, dt, 20000, false);
  EXPECT_NEAR(lumped->tip_displacement() / modal->tip_displacement(), 1.0, 1e-10);
  EXPECT_NEAR(lumped->attachment_motion().velocity_world.z() /
                modal->attachment_motion().velocity_world.z(),
              1.0, 1e-10);
  EXPECT_NEAR(lumped->energies().drive_work / modal->energies().drive_work, 1.0, 1e-10);
}

// The lumped model's mass and stiffness are mode 1's, normalised to the cavity-centre z
// displacement: omega_1^2 = k/m and c = 2 zeta omega_1 m exactly (rounding, relative 1e-14).
// Bare beam with the reference point on the tip (no setback): every cantilever mode has
// int phi^2 dx = L phi(L)^2 / 4 (Blevins' normalisation phi(L) = 2, int phi^2 = L), so all
// modal masses are m_beam / 4. Mesh error: 1.6e-5 for mode 4 at 40 elements, falling as h^4,
// so 80 elements and relative 1e-5 leave a margin of ~10.
TEST(FemLumpedModal, LumpedEquivalentOfScene)
{
  const StructureInputs    c  = scene("eb");
  const BeamModel        m  = build_beam_model(c.beam, cavity_tip_body(c.beam, c.cavity),
                                               MassMatrix::consistent, c.drive_location);
  const LumpedEquivalent l  = lumped_equivalent(m.modal_data(1));
  EXPECT_NEAR(l.stiffness / l.mass / (m.modes.omega[0] * m.modes.omega[0]), 1.0, 1e-14);
  EXPECT_NEAR(l.damping / (2.0 * c.beam.damping_ratio * m.modes.omega[0] * l.mass), 1.0, 1e-14);

  StructureInputs bare    = scene("eb", 4, 80);
  bare.cavity.mass      = 0.0;
  bare.cavity.setback   = 0.0;
  const double      mb  = c.beam.density * c.beam.width * c.beam.thickness * c.beam.length;
  const ModesReport r   = describe_modes(bare);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(r.modes.modal_masses()[i] / (0.25 * mb), 1.0, 1e-6) << "mode " << i + 1;
}

// EB full vs EB modal with all 2N modes: the modal transformation diagonalises M, K and the
// modal C at once, so receptance and central-difference history agree to rounding (relative
// 1e-8: the eigenpairs carry relative errors ~1e-12 (cond(K) ~ 1e8 times 1e-16 ...), which the
// resonance at 38 Hz amplifies by Q = 1/(2 zeta) = 250; measured 2e-9 there). With K < 2N
// the truncation error of the receptance at 38 Hz falls as modes are added, and K = 4 is within
// relative 1e-3 there (the neglected modes' quasi-static share of the stinger-driven tip).
TEST(FemLumpedModal, EbFullVersusModal)
{
  const unsigned int n    = 8; // 16 unknowns keep the all-modes comparison cheap
  const auto         full = make_structure(scene("eb", 4, n));
  const auto         all  = make_structure(scene("eb-modal", 2 * n, n));
  for (const double f : {20.0, 38.0, 150.0, 800.0})
  {
    const std::complex<double> hf = full->tip_receptance(f), ha = all->tip_receptance(f);
    EXPECT_NEAR(std::abs(hf - ha) / std::abs(hf), 0.0, 1e-8) << f << " Hz";
  }
  double previous = 1.0;
  for (unsigned int k = 1; k <= 6; ++k)
  {
    const auto   red = make_structure(scene("eb-modal", k, n));
    const double err = std::abs(red->tip_receptance(38.0) - full->tip_receptance(38.0)) /
                       std::abs(full->tip_receptance(38.0));
    EXPECT_LT(err, previous) << "K = " << k;
    if (k == 4)
    {
      EXPECT_LT(err, 1e-3);
    }
    previous = err;
  }
  // Same step for both (the full model's, which is stable for the modal one too).
  const double dt = 0.9 * full->stable_step();
  run_steps(*full, dt, 5000, true);
  run_steps(*all, dt, 5000, true);
  EXPECT_NEAR(full->tip_displacement() / all->tip_displacement(), 1.0, 1e-9);
  const pdamp::CavityMotion a = full->attachment_motion(), b = all->attachment_motion();
  EXPECT_LT((a.position_world - b.position_world).norm() / std::abs(full->tip_displacement()),
            1e-9);
  EXPECT_NEAR(a.angular_velocity_world.y() / b.angular_velocity_world.y(), 1.0, 1e-9);
  EXPECT_NEAR(full->energies().wrench_work / all->energies().wrench_work, 1.0, 1e-9);
}

// What `pdamp modes` prints: the stable step is the stepped model's; effective masses over all
// 2N modes sum to r^T M r (completeness of the mass-normalised modes; rounding, relative
// 1e-10), mode 1 carrying most of it (61 % for a bare cantilever, Blevins); shapes at the
// nodes have the clamped root's zero in row 0 and the tip's deflection in the last row.
TEST(FemLumpedModal, ModesReportConsistent)
{
  const unsigned int n  = 10;
  const ModesReport  eb = describe_modes(scene("eb", 2 * n, n));
  EXPECT_EQ(eb.stable_step, make_structure(scene("eb", 4, n))->stable_step());
  const ModesReport red = describe_modes(scene("eb-modal", 3, n));
  EXPECT_NEAR(red.stable_step * red.modes.omega[2], 2.0, 1e-14);
  EXPECT_EQ(red.stable_step, make_structure(scene("eb-modal", 3, n))->stable_step());

  const LinearSystem s   = build_system(scene("eb", 4, n));
  const double       rmr = s.base_influence.dot(s.mass * s.base_influence);
  EXPECT_NEAR(eb.modes.effective_masses().sum() / rmr, 1.0, 1e-10);
  EXPECT_GT(eb.modes.effective_masses()[0] / rmr, 0.55);

  ASSERT_EQ(eb.node_coordinates.size(), n + 1);
  ASSERT_EQ(eb.node_translation.rows(), n + 1);
  EXPECT_EQ(eb.node_translation(0, 0), 0.0);
  EXPECT_EQ(eb.node_rotation(0, 0), 0.0);
  // Cavity z = w_tip - s theta_tip (tip_body.h).
  const StructureInputs c = scene("eb", 4, n);
  EXPECT_NEAR((eb.node_translation(n, 0) - c.cavity.setback * eb.node_rotation(n, 0)) /
                eb.modes.attachment(2, 0),
              1.0, 1e-12);
}
