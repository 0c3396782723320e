// The coupling boundary of the EB beam: attachment motion of the cavity centre and the
// projection of a wrench, against beam statics in closed form.
#include "fem/beam_model.h"
#include "fem/linear_structure.h"
#include "fem/structure_factory.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace pdamp::fem;

namespace
{
  StructureInputs scene()
  {
    StructureInputs c;
    c.structure.model = pdamp::fem::StructureModel::eb;
    c.beam.elements   = 6;
    return c;
  }
} // namespace

// A wrench at the cavity centre (setback s, height e above the neutral axis) acts on the tip
// node as F_z plus the moment -(s F_z + e F_x + M_y) about the tip's slope (tip_body.h).
// Static tip deflection and slope from the closed forms P L^3/(3EI) + C L^2/(2EI) and
// P L^2/(2EI) + C L/EI (C the moment turning the slope positive), exact at the nodes
// (relative 1e-10 as in the static deflection test). The motion then reported for the centre
// is (-e theta, 0, w - s theta) with rotation -theta about y.
TEST(FemAttachment, WrenchAndMotionMatchStatics)
{
  const StructureInputs c   = scene();
  const LinearSystem  sys = build_system(c);
  const double        ei  = c.beam.youngs_modulus * c.beam.width * std::pow(c.beam.thickness, 3) / 12.0;
  const double        l   = c.beam.length;
  const double        s   = c.cavity.setback;
  const double        e   = 0.5 * c.beam.thickness + c.cavity.offset;

  LinearStructure     st(sys);
  pdamp::CavityWrench w;
  w.force_world  = Eigen::Vector3d(0.3, 0.7, -0.2); // y has no effect (in-plane model)
  w.moment_world = Eigen::Vector3d(0.1, 4e-3, 0.2); // so have x and z
  Eigen::Matrix<double, 6, 1> w6;
  w6 << w.force_world, w.moment_world;
  const Eigen::VectorXd u = sys.stiffness.ldlt().solve(sys.attachment.transpose() * w6);

  const double p     = w.force_world.z();
  const double couple = -(s * w.force_world.z() + e * w.force_world.x() + w.moment_world.y());
  const double w_tip = p * l * l * l / (3.0 * ei) + couple * l * l / (2.0 * ei);
  const double theta = p * l * l / (2.0 * ei) + couple * l / ei;
  const Eigen::Index n = u.size();
  EXPECT_NEAR(u[n - 2] / w_tip, 1.0, 1e-10);
  EXPECT_NEAR(u[n - 1] / theta, 1.0, 1e-10);

  st.set_state(u, 0.5 * u);
  const pdamp::CavityMotion m = st.attachment_motion();
  const Eigen::Vector3d rest(l - s, 0.0, e);
  const Eigen::Vector3d expected = rest + Eigen::Vector3d(-e * theta, 0.0, w_tip - s * theta);
  EXPECT_LT((m.position_world - expected).norm(), 1e-10 * std::abs(w_tip));
  EXPECT_NEAR(m.velocity_world.z() / (0.5 * (w_tip - s * theta)), 1.0, 1e-10);
  EXPECT_NEAR(m.angular_velocity_world.y() / (-0.5 * theta), 1.0, 1e-10);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_LT((m.rotation_world - r).norm(), 1e-12);
  EXPECT_NEAR(st.tip_displacement() / (w_tip - s * theta), 1.0, 1e-10);
  // The pose alone (what a coupled step with one DEM step per structure step uses) is the
  // motion's position and rotation to the bit.
  const pdamp::CavityMotion pose = st.attachment_pose();
  EXPECT_EQ(pose.position_world, m.position_world);
  EXPECT_EQ(pose.rotation_world, m.rotation_world);
}
