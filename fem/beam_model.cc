#include "fem/beam_model.h"

#include "core/invalid_parameter.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace pdamp::fem
{
  ModalData BeamModel::modal_data(const unsigned int k) const
  {
    const Eigen::VectorXd zeta = Eigen::VectorXd::Constant(k, damping_ratio);
    return project_modes(system, modes, zeta, k);
  }

  BeamModel build_beam_model(const BeamParameters& beam,
                             const TipBody&        tip,
                             const MassMatrix      mass_matrix,
                             const double          drive_location)
  {
    EulerBernoulliBeam eb(beam, tip, mass_matrix);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> a = eb.attachment_map();
    Eigenmodes modes = solve_eigenmodes(eb.stiffness(), eb.mass(), a);

    const Eigen::VectorXd stinger = eb.point_load(drive_location);
    const double          phi_c1  = a.row(2).dot(modes.shapes.col(0));
    const double          phi_s1  = stinger.dot(modes.shapes.col(0));
    // A stinger at (or numerically at) a node of mode 1 cannot drive it.
    if (!(std::abs(phi_s1) > 1e-6 * std::abs(phi_c1)))
      reject_parameter("drive/location", drive_location, "lies at a node of mode 1");

    LinearSystem s;
    s.model     = "eb";
    s.mass      = eb.mass();
    s.stiffness = eb.stiffness();
    s.damping   = modal_damping_matrix(
      eb.mass(), modes, Eigen::VectorXd::Constant(modes.omega.size(), beam.damping_ratio));
    const double scale      = phi_c1 / phi_s1;
    s.drive                 = scale * stinger;
    s.attachment            = a;
    s.base_influence        = eb.rigid_translation();
    s.attachment_rest_world = eb.attachment_rest_world();
    s.validate();
    return BeamModel{std::move(eb), std::move(modes), std::move(s), scale, beam.damping_ratio};
  }

  LumpedEquivalent lumped_equivalent(const ModalData& data)
  {
    data.validate();
    const double phi_c = data.attachment(2, 0);
    if (!(std::abs(phi_c) > 0.0))
      throw std::invalid_argument("lumped model: mode 1 does not move the cavity");
    LumpedEquivalent l;
    l.mass      = 1.0 / (phi_c * phi_c);
    l.stiffness = data.omega[0] * data.omega[0] * l.mass;
    l.damping   = 2.0 * data.damping_ratio[0] * std::sqrt(l.stiffness * l.mass);
    return l;
  }

  LinearSystem lumped_system(const LumpedEquivalent& lumped, const Eigen::Vector3d& rest_world)
  {
    LinearSystem s;
    s.model          = "lumped";
    s.mass           = Eigen::MatrixXd::Constant(1, 1, lumped.mass);
    s.stiffness      = Eigen::MatrixXd::Constant(1, 1, lumped.stiffness);
    s.damping        = Eigen::MatrixXd::Constant(1, 1, lumped.damping);
    s.drive          = Eigen::VectorXd::Ones(1); // the drive acts at the mass
    s.attachment     = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 1);
    s.attachment(2, 0) = 1.0;                     // the unknown is the cavity's z displacement
    s.base_influence = Eigen::VectorXd::Ones(1);
    s.attachment_rest_world = rest_world;
    s.validate();
    return s;
  }
} // namespace pdamp::fem
