// Modes of the solid against beam theory, their convergence and classes, the static tip
// load, Q1 locking, and the modal reduction against the lumped model.
#include "core/constants.h"
#include "fem/beam_model.h"
#include "fem/linear_structure.h"
#include "fem/modal_reduction.h"
#include "fem/solid/solid_factory.h"
#include "solid_test_support.h"

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>

using namespace pdamp::fem;
using pdamp::two_pi;

namespace
{

  // Frequency of the n-th (1-based) mode of a class, 0 if not among the computed modes.
  double class_frequency(const SolidModes& m, ModeClass kind, unsigned int n)
  {
    for (std::size_t i = 0; i < m.classes.size(); ++i)
      if (m.classes[i].kind == kind && m.classes[i].order == n)
        return m.data.omega[static_cast<Eigen::Index>(i)] / two_pi;
    return 0.0;
  }

  struct TableRow
  {
    unsigned int cells, unknowns;
    double       f[4], torsion, lateral, solve_seconds, stable_step;
  };

  TableRow table_row(const SolidModel& m)
  {
    const auto       t0 = std::chrono::steady_clock::now();
    const SolidModes s  = m.modes(SolidMass::consistent, 10);
    TableRow         r{};
    r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.cells         = m.discretization().stats().n_cells;
    r.unknowns      = m.discretization().n_unknowns();
    for (unsigned int i = 0; i < 4; ++i)
      r.f[i] = class_frequency(s, ModeClass::vertical_bending, i + 1);
    r.torsion = class_frequency(s, ModeClass::torsion, 1);
    r.lateral = class_frequency(s, ModeClass::lateral_bending, 1);
    const SolidExplicitStructure full(m.explicit_setup(m.modes(SolidMass::lumped, 12)));
    r.stable_step = full.stable_step();
    return r;
  }

  void print_row(unsigned int refinement, const TableRow& r)
  {
    std::printf("  %2u %6u %8u %9.4f %9.4f %9.4f %9.3f %9.3f %9.3f %8.2f %10.4g\n", refinement,
                r.cells, r.unknowns, r.f[0], r.f[1], r.f[2], r.f[3], r.torsion, r.lateral,
                r.solve_seconds, r.stable_step);
  }

  void print_header(const Eigen::VectorXd& eb)
  {
    std::printf("  Q2 solid, scene (cavity 2 g); vertical bending f1..f4, first torsion and "
                "lateral [Hz]\n   r  cells unknowns        f1        f2        f3        f4"
                "   torsion   lateral  solve s  stable dt s\n");
    std::printf("  EB (40 elements)  %9.4f %9.4f %9.4f %9.3f\n", eb[0], eb[1], eb[2], eb[3]);
  }
} // namespace

// f1 of the solid at the default mesh (refinement 1, Q2) within 1 % of Euler-Bernoulli (the
// required tolerance, relative). The solid is stiffer, measured +0.9 %: the clamp holds the
// root section's Poisson contraction (and the anticlastic curvature of this 8.6:1 wide bar),
// which beam theory leaves free; with nu = 0 the two agree to 1e-4 (second check, relative
// 1e-3: the remaining difference is mesh error, shear (~2e-4) and the rigid footprint).
TEST(SolidModes, FirstModeAgainstEulerBernoulli)
{
  const Eigen::VectorXd eb = test::eb_frequencies_hz(test::solid_scene());
  const SolidModes      m  = test::scene_model(1).modes(SolidMass::consistent, 1);
  const double          f1 = m.data.omega[0] / two_pi;
  std::printf("  f1: solid %.4f Hz, EB %.4f Hz, ratio %.5f\n", f1, eb[0], f1 / eb[0]);
  EXPECT_NEAR(f1 / eb[0], 1.0, 0.01);
  EXPECT_GT(f1, eb[0]);

  StructureInputs no_poisson = test::solid_scene();
  no_poisson.beam.poisson  = 0.0;
  const SolidModel m0(no_poisson, test::solid_options(1));
  const double     f0 = m0.modes(SolidMass::consistent, 1).data.omega[0] / two_pi;
  std::printf("  nu = 0: solid %.4f Hz, EB %.4f Hz, ratio %.6f\n", f0, eb[0], f0 / eb[0]);
  EXPECT_NEAR(f0 / eb[0], 1.0, 1e-3);
}

// f1..f3 converge under refinement: with nested meshes and the consistent mass the
// frequencies fall monotonically (min-max principle; relative 2e-7 allowed: the eigensolver's
// rounding, eps cond(M^-1 K) = 2e-16 x 8e8). The table (elements, unknowns, f1..f4, first
// torsion and lateral, solve time, explicit stable step) is printed; the refinement-2 row and
// the contraction of the differences are in SolidModesLong.ConvergenceTable.
TEST(SolidModes, ConvergenceUnderRefinement)
{
  print_header(test::eb_frequencies_hz(test::solid_scene()));
  const TableRow r0 = table_row(test::scene_model(0));
  print_row(0, r0);
  const TableRow r1 = table_row(test::scene_model(1));
  print_row(1, r1);
  for (int i = 0; i < 3; ++i)
    EXPECT_LE(r1.f[i], r0.f[i] * (1.0 + 2e-7)) << "f" << i + 1;
  EXPECT_LE(r1.torsion, r0.torsion * (1.0 + 2e-7));
  // Halving every element roughly halves the explicit stable step (h / wave speed).
  EXPECT_NEAR(r1.stable_step / r0.stable_step, 0.5, 0.1);
}

// The long rows: refinement 2 (3264 cells, 9e4 unknowns, about two minutes). f1..f3 keep
// falling (relative 2e-7 for rounding, as above) and the changes contract: the 1 -> 2 change is
// below the 0 -> 1 change (convergence; the clamped root edges' singularity keeps the rate
// below the smooth-solution h^4 of Q2).
TEST(SolidModesLong, ConvergenceTable)
{
  print_header(test::eb_frequencies_hz(test::solid_scene()));
  TableRow rows[3];
  for (unsigned int r = 0; r <= 2; ++r)
  {
    const SolidModel m(test::solid_scene(), test::solid_options(r));
    rows[r] = table_row(m);
    print_row(r, rows[r]);
  }
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_LE(rows[2].f[i], rows[1].f[i] * (1.0 + 2e-7)) << "f" << i + 1;
    EXPECT_LT(rows[1].f[i] - rows[2].f[i], rows[0].f[i] - rows[1].f[i]) << "f" << i + 1;
  }
}

// Torsion and lateral bending are found and named among the first ten modes, in the order
// beam theory gives (vertical 1, vertical 2, lateral 1, torsion 1, vertical 3): lateral
// bending scales with b/h = 8.6 over vertical (~330 Hz bare) and Saint-Venant torsion gives
// c/(4L) = 570 Hz. Each class takes more than 90 % of its mode's kinetic energy.
TEST(SolidModes, TorsionAndLateralClassified)
{
  const SolidModes m = test::scene_model(1).modes(SolidMass::consistent, 10);
  const char* expected[] = {"vertical bending 1", "vertical bending 2", "lateral bending 1",
                            "torsion 1", "vertical bending 3"};
  for (std::size_t i = 0; i < 5; ++i)
  {
    EXPECT_EQ(m.classes[i].label(), expected[i]) << "mode " << i + 1;
    const ModeShares& s = m.classes[i].shares;
    EXPECT_GT(std::max({s.vertical, s.lateral, s.torsion}), 0.9) << "mode " << i + 1;
  }
  const double torsion = class_frequency(m, ModeClass::torsion, 1);
  EXPECT_GT(torsion, 500.0);
  EXPECT_LT(torsion, 650.0);
}

// Static load P on the cavity body (z): its centre deflects by beam theory for a cantilever
// that is rigid under the bonded footprint, flexible length a = x_min, load at d = x_c - a
// beyond: w = P ((a + d)^3 - d^3) / (3 E I). Within 2 % (relative, the required tolerance);
// measured -1.5 %: the solid is stiffer by the clamp's restraint of the Poisson contraction
// (as f1, twice the relative effect since f ~ sqrt(k)), slightly softer by shear (2e-4) and
// by the footprint being bonded on the top face only.
TEST(SolidModes, StaticTipLoad)
{
  const SolidDiscretization& d = test::scene_model(1).discretization();
  const BeamParameters       beam;
  Eigen::VectorXd            f = Eigen::VectorXd::Zero(d.n_unknowns());
  const double               p = 1.0;
  f[d.body_index() + 2]        = p;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(d.stiffness());
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd u  = ldlt.solve(f);
  const double          a  = d.footprint().x_min;
  const double          dd = d.attachment_rest_world().x() - a;
  const double ei = beam.youngs_modulus * beam.width * std::pow(beam.thickness, 3) / 12.0;
  const double w  = p * (std::pow(a + dd, 3) - std::pow(dd, 3)) / (3.0 * ei);
  std::printf("  tip deflection: solid %.6e m, beam theory %.6e m, ratio %.5f\n",
              u[d.body_index() + 2], w, u[d.body_index() + 2] / w);
  EXPECT_NEAR(u[d.body_index() + 2] / w, 1.0, 0.02);
}

// Q1 locks in bending (linear elements through 4.45 mm, 2-8 times longer): f1 is far above
// beam theory, Q2 is not. Measured and printed (base mesh: Q1 2.07 x EB; refinement 1:
// 1.39 x); asserted at refinement 1: Q1's error above 10 % (ten times the 1 % target: unusable),
// Q2's within the 1 % of FirstModeAgainstEulerBernoulli.
TEST(SolidModes, LinearElementsLock)
{
  const Eigen::VectorXd eb = test::eb_frequencies_hz(test::solid_scene());
  for (unsigned int r = 0; r <= 1; ++r)
  {
    const double q1 = test::scene_model(r, 1).modes(SolidMass::consistent, 1).data.omega[0] / two_pi;
    const double q2 = test::scene_model(r, 2).modes(SolidMass::consistent, 1).data.omega[0] / two_pi;
    std::printf("  r = %u: f1 Q1 %.3f Hz (%.3f x EB), Q2 %.4f Hz (%.4f x EB)\n", r, q1, q1 / eb[0],
                q2, q2 / eb[0]);
    if (r == 1)
    {
      EXPECT_GT(q1 / eb[0], 1.1);
      EXPECT_NEAR(q2 / eb[0], 1.0, 0.01);
    }
  }
}

// solid-modal with K = 1 is the lumped model built from the solid's first mode, written in
// the modal coordinate (as the EB test): frequency, receptance and a driven history agree to
// rounding (relative 1e-12 single quantities, 1e-10 after 20000 steps). The drive is scaled
// to the same first-mode modal force: drive[0] = attachment(2, 0) (relative 1e-12).
TEST(SolidModes, ModalK1MatchesLumped)
{
  const StructureInputs c = test::solid_scene("solid-modal", 1);
  const SolidModel&   m = test::scene_model(0);
  const ModalData     d = m.modes(SolidMass::consistent, 1).selected(SolidModeSelection::first, 1);
  EXPECT_NEAR(d.drive[0] / d.attachment(2, 0), 1.0, 1e-12);
  LinearStructure lumped(lumped_system(lumped_equivalent(d), d.attachment_rest_world));
  const auto      modal = make_solid_structure(c, test::solid_options(0));
  EXPECT_EQ(modal->model(), "solid-modal");
  EXPECT_NEAR(lumped.stable_step() / modal->stable_step(), 1.0, 1e-12);
  for (const double f : {10.0, 38.0, 38.6, 45.0, 120.0})
  {
    const std::complex<double> hl = lumped.tip_receptance(f), hm = modal->tip_receptance(f);
    EXPECT_NEAR(std::abs(hl - hm) / std::abs(hl), 0.0, 1e-12) << f << " Hz";
  }
  for (Structure* s : {static_cast<Structure*>(&lumped), modal.get()})
  {
    s->set_drive(HarmonicDrive{1e-3, 38.0});
    for (int i = 0; i < 20000; ++i)
    {
      pdamp::CavityWrench w;
      w.force_world.z() = 1e-3 * std::cos(0.01 * i);
      s->apply_wrench(w);
      s->step(1e-4);
    }
  }
  EXPECT_NEAR(lumped.tip_displacement() / modal->tip_displacement(), 1.0, 1e-10);
  EXPECT_NEAR(lumped.energies().drive_work / modal->energies().drive_work, 1.0, 1e-10);
}

// The report of `pdamp modes`: K modes with classes, masses and steps; the vertical-bending
// selection skips lateral and torsion modes.
TEST(SolidModes, ReportAndSelection)
{
  const SolidModesReport r = describe_solid_modes(test::solid_scene("solid-modal", 4), test::solid_options(0));
  ASSERT_EQ(r.modes.n_modes(), 4u);
  EXPECT_EQ(r.classes[2].label(), "lateral bending 1");
  EXPECT_NEAR(r.stable_step * r.modes.omega[3], 2.0, 1e-12);
  EXPECT_GT(r.stable_step, r.explicit_stable_step);
  // Modal mass of mode 1 at the cavity: between the tip body and the whole structure.
  const double bar = 2700.0 * 0.3048 * 0.0381 * 4.45e-3;
  EXPECT_GT(r.modes.modal_masses()[0], 2e-3);
  EXPECT_LT(r.modes.modal_masses()[0], bar);
  EXPECT_LT(r.modes.effective_masses().sum(), bar + 2e-3);

  const SolidModesReport v = describe_solid_modes(test::solid_scene("solid-modal", 3), test::solid_options(0),
                                                  SolidModeSelection::vertical_bending);
  ASSERT_EQ(v.modes.n_modes(), 3u);
  for (unsigned int i = 0; i < 3; ++i)
    EXPECT_EQ(v.classes[i].label(), "vertical bending " + std::to_string(i + 1));
  EXPECT_EQ(v.mode_numbers[2], 5u);
}
