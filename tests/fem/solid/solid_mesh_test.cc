// Mesh, footprint, mass matrices and the rigid tie of the solid model.
#include "fem/solid/solid_discretization.h"
#include "fem/solid/solid_geometry.h"
#include "solid_test_support.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

using namespace pdamp::fem;

namespace
{
  double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }
} // namespace

// The scene's footprint (solid_geometry.h): x from L - 5 - 3.34 - 1.6 mm to the free end,
// |y| <= 4.725 + 1.6 mm. Absolute 1e-12 m: rounding of sums of millimetre values.
TEST(SolidMesh, FootprintOfScene)
{
  const BeamParameters   beam;
  const CavityParameters cavity;
  const Footprint        f = cavity_footprint(beam, cavity);
  EXPECT_NEAR(f.x_min, 0.3048 - 9.94e-3, 1e-12);
  EXPECT_NEAR(f.x_max, 0.3048, 1e-12);
  EXPECT_NEAR(f.y_max, 6.325e-3, 1e-12);
  EXPECT_NEAR(f.y_min, -6.325e-3, 1e-12);
  const Eigen::Vector3d c = cavity_centre(beam, cavity);
  EXPECT_NEAR(c.x(), 0.2998, 1e-12);
  EXPECT_NEAR(c.z(), 0.5 * 4.45e-3 + 6.325e-3, 1e-12);
}

// Base layout: 16 graded root elements + 1 footprint element along x, 3 across, 1 through;
// refinement r multiplies each count by 2^r. Step sums equal the bar's dimensions (relative
// 1e-14: rounding of at most 1000 additions).
TEST(SolidMesh, LayoutCountsAndSums)
{
  const BeamParameters beam;
  const Footprint      f = cavity_footprint(beam, CavityParameters{});
  for (unsigned int r = 0; r < 3; ++r)
  {
    const SolidMeshLayout l = solid_mesh_layout(beam, f, r);
    EXPECT_EQ(l.n_cells(), 51u << (3 * r));
    EXPECT_NEAR(sum(l.x_steps) / beam.length, 1.0, 1e-14);
    EXPECT_NEAR(sum(l.y_steps) / beam.width, 1.0, 1e-14);
    EXPECT_NEAR(sum(l.z_steps) / beam.thickness, 1.0, 1e-14);
    // Graded towards the root, the largest element below 8 thicknesses long.
    EXPECT_LT(l.x_steps.front(), l.x_steps[l.x_steps.size() - 2]);
    EXPECT_LT(*std::max_element(l.x_steps.begin(), l.x_steps.end()) / l.z_steps.front(), 8.0);
  }
  EXPECT_THROW(solid_mesh_layout(beam, f, 7), std::invalid_argument);
}

// Both mass matrices carry the bar's mass rho L b h along each axis: the consistent one by
// the partition of unity (r^T M r = int rho dV for any quadrature exact on constants), the
// Gauss-Lobatto one because its weights sum to the cell volume. Relative 1e-12: rounding of
// sums over up to 1e5 entries. Degrees 1..3 on the base mesh; the cavity is not in them.
TEST(SolidMesh, TotalMassOfMassMatrices)
{
  const BeamParameters beam;
  const double         m = beam.density * beam.length * beam.width * beam.thickness;
  for (unsigned int degree = 1; degree <= 3; ++degree)
  {
    const SolidDiscretization d(beam, CavityParameters{}, 0.0, test::solid_options(0, degree));
    for (unsigned int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(d.bar_translation_mass(false, c) / m, 1.0, 1e-12) << "Q" << degree;
      EXPECT_NEAR(d.bar_translation_mass(true, c) / m, 1.0, 1e-12) << "Q" << degree;
    }
    EXPECT_NEAR(d.dof_lumped_mass().sum() / (3.0 * m), 1.0, 1e-12);
  }
}

// The tie: for a rigid rotation theta about the cavity centre given to all free nodes and to
// the body, T q is that rotation at every node that is not clamped, tied nodes included
// (absolute 1e-15 m per 1e-3 rad: rounding of coordinates of 0.3 m). The body's mass block
// is the box of the inside dimensions.
TEST(SolidMesh, FootprintMovesWithTheBody)
{
  const SolidDiscretization& d = test::scene_model(0).discretization();
  const Eigen::Vector3d      theta(1e-3, -2e-3, 3e-3);
  const Eigen::Vector3d      centre = d.attachment_rest_world();
  const auto&                t      = d.expansion();
  Eigen::VectorXd            q      = Eigen::VectorXd::Zero(d.n_unknowns());
  for (int col = 0; col < static_cast<int>(d.body_index()); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(t, col); it; ++it)
    {
      const Eigen::Vector3d u = theta.cross(d.dof_points().col(it.row()) - centre);
      q[col]                  = u[d.dof_components()[static_cast<std::size_t>(it.row())]];
    }
  q.tail<3>() = theta;
  const Eigen::VectorXd u       = t * q;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = t; // per-row entry counts
  unsigned int          n_moved = 0, n_tied_checked = 0;
  for (Eigen::Index i = 0; i < u.size(); ++i)
  {
    if (rows.row(i).nonZeros() == 0)
      continue; // clamped
    const Eigen::Vector3d expected = theta.cross(d.dof_points().col(i) - centre);
    EXPECT_NEAR(u[i], expected[d.dof_components()[static_cast<std::size_t>(i)]], 1e-15);
    ++n_moved;
    n_tied_checked += rows.row(i).nonZeros() > 1 ? 1 : 0;
  }
  EXPECT_EQ(n_moved, d.stats().n_dofs - d.stats().n_clamped);
  EXPECT_GT(n_tied_checked, 0u);
  EXPECT_EQ(n_tied_checked, d.stats().n_tied);
  const CavityParameters cav;
  EXPECT_NEAR(d.body_mass()(0, 0), cav.mass, 1e-18);
  EXPECT_NEAR(d.body_mass()(4, 4), cav.mass * (cav.length * cav.length + cav.height * cav.height) / 12.0,
              1e-20);
  EXPECT_NEAR(d.stats().footprint_area, cavity_footprint(BeamParameters{}, cav).area(), 1e-15);
}

// The Gmsh file (meshes/solid_bar.msh, base mesh, written by scripts/write_solid_mesh.py)
// and the generated mesh are the same mesh: equal sizes and tied area, the same support
// points (absolute 1e-15 m, rounding of 0.3 m), and the same first six frequencies to
// relative 2e-7 (the cell order and so the dof numbering and the Cholesky ordering differ;
// rounding in the factorisation perturbs the eigenvalues by up to eps cond(M^-1 K) =
// 2e-16 x 8e8). Refinement 1 of the file is compared by its sizes.
TEST(SolidMesh, GeneratedAndFileMeshAgree)
{
  const StructureInputs c    = test::solid_scene();
  SolidParameters     file = test::solid_options(0);
  file.mesh_file           = PDAMP_SOURCE_DIR "/meshes/solid_bar.msh";
  const SolidModel  from_file(c, file);
  const SolidModel& generated = test::scene_model(0);
  const auto &      a = from_file.discretization().stats(), &b = generated.discretization().stats();
  EXPECT_EQ(a.n_cells, b.n_cells);
  EXPECT_EQ(a.n_dofs, b.n_dofs);
  EXPECT_EQ(a.n_tied, b.n_tied);
  EXPECT_EQ(a.n_clamped, b.n_clamped);
  EXPECT_NEAR(a.footprint_area / b.footprint_area, 1.0, 1e-12);
  // Same support points, compared as sorted lists.
  auto sorted_points = [](const SolidDiscretization& d) {
    std::vector<std::array<double, 4>> p;
    for (Eigen::Index i = 0; i < d.dof_points().cols(); ++i)
      p.push_back({d.dof_points()(0, i), d.dof_points()(1, i), d.dof_points()(2, i),
                   static_cast<double>(d.dof_components()[static_cast<std::size_t>(i)])});
    for (auto& q : p) // round to 1e-12 m so that equal points sort alike
      for (int k = 0; k < 3; ++k)
        q[static_cast<std::size_t>(k)] = std::round(q[static_cast<std::size_t>(k)] * 1e12) / 1e12;
    std::sort(p.begin(), p.end());
    return p;
  };
  const auto pa = sorted_points(from_file.discretization()), pb = sorted_points(generated.discretization());
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k)
      ASSERT_NEAR(pa[i][k], pb[i][k], 1e-15) << i;
  const SolidModes ma = from_file.modes(SolidMass::consistent, 6);
  const SolidModes mb = generated.modes(SolidMass::consistent, 6);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(ma.data.omega[i] / mb.data.omega[i], 1.0, 2e-7) << "mode " << i + 1;
    EXPECT_EQ(ma.classes[static_cast<std::size_t>(i)].label(), mb.classes[static_cast<std::size_t>(i)].label());
  }
  // Mode-1 projections: eigenvector error ~ eigenvalue error / relative gap (0.8), 1e-6.
  EXPECT_NEAR(ma.data.attachment(2, 0) / mb.data.attachment(2, 0), 1.0, 1e-6);
  EXPECT_NEAR(ma.data.drive[0] / mb.data.drive[0], 1.0, 1e-6);

  file.refinement = 1;
  const SolidDiscretization refined(c.beam, c.cavity, 0.0, file);
  EXPECT_EQ(refined.stats().n_cells, test::scene_model(1).discretization().stats().n_cells);
  EXPECT_EQ(refined.stats().n_unknowns, test::scene_model(1).discretization().stats().n_unknowns);
}

// A missing mesh file is refused naming solid/mesh_file; so is a degree outside 1..4.
TEST(SolidMesh, BadInputRefused)
{
  SolidParameters s = test::solid_options(0);
  s.mesh_file       = "/nonexistent/bar.msh";
  try
  {
    SolidDiscretization d(BeamParameters{}, CavityParameters{}, 0.0, s);
    ADD_FAILURE() << "missing mesh accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("solid/mesh_file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SolidDiscretization(BeamParameters{}, CavityParameters{}, 0.0, test::solid_options(0, 5)),
               std::invalid_argument);
}
