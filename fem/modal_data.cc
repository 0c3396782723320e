#include "fem/modal_data.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace pdamp::fem
{
  Eigen::VectorXd ModalData::frequencies_hz() const { return omega / two_pi; }

  Eigen::VectorXd ModalData::modal_masses() const
  {
    return attachment.row(2).transpose().array().square().inverse().matrix();
  }

  Eigen::VectorXd ModalData::effective_masses() const
  {
    return participation.array().square().matrix();
  }

  ModalData ModalData::first(const unsigned int k) const
  {
    if (k < 1 || k > n_modes())
      reject_parameter("structure/modes", k, "must lie between 1 and the modes available");
    ModalData d;
    d.model                 = model;
    d.omega                 = omega.head(k);
    d.damping_ratio         = damping_ratio.head(k);
    d.attachment            = attachment.leftCols(k);
    d.drive                 = drive.head(k);
    d.participation         = participation.head(k);
    d.attachment_rest_world = attachment_rest_world;
    return d;
  }

  void ModalData::validate() const
  {
    const Eigen::Index k = omega.size();
    if (k < 1 || damping_ratio.size() != k || attachment.cols() != k || drive.size() != k ||
        participation.size() != k)
      throw std::invalid_argument("modal data of model '" + model + "': sizes disagree");
    for (Eigen::Index i = 0; i < k; ++i)
    {
      if (!(omega[i] > 0.0) || !std::isfinite(omega[i]) || (i > 0 && omega[i] < omega[i - 1]))
        throw std::invalid_argument("modal data of model '" + model +
                                    "': frequencies must be positive and ascending");
      if (!(damping_ratio[i] >= 0.0 && damping_ratio[i] < 1.0))
        reject_parameter("beam/damping_ratio", damping_ratio[i], "must lie in [0, 1)");
    }
    if (!attachment.allFinite() || !drive.allFinite() || !participation.allFinite())
      throw std::invalid_argument("modal data of model '" + model + "': non-finite entries");
  }

  Eigenmodes solve_eigenmodes(const Eigen::MatrixXd&                          stiffness,
                              const Eigen::MatrixXd&                          mass,
                              const Eigen::Matrix<double, 6, Eigen::Dynamic>& attachment)
  {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      stiffness, mass, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (eig.info() != Eigen::Success)
      throw std::invalid_argument("modal analysis: mass matrix not positive definite");
    Eigenmodes modes;
    const Eigen::VectorXd lambda = eig.eigenvalues();
    if (!(lambda.minCoeff() > 0.0))
      throw std::invalid_argument("modal analysis: stiffness matrix not positive definite "
                                  "(structure not supported)");
    modes.omega  = lambda.array().sqrt().matrix();
    modes.shapes = eig.eigenvectors();
    for (Eigen::Index i = 0; i < modes.shapes.cols(); ++i)
    {
      auto phi = modes.shapes.col(i);
      // Renormalise (the solver's B-normalisation is already close) and fix the sign so that
      // output is reproducible across platforms.
      phi /= std::sqrt(phi.dot(mass * phi));
      const double   tip = attachment.row(2).dot(phi);
      Eigen::Index   largest;
      phi.cwiseAbs().maxCoeff(&largest);
      const double reference =
        std::abs(tip) > 1e-9 * phi.cwiseAbs().maxCoeff() ? tip : phi[largest];
      if (reference < 0.0)
        phi = -phi;
    }
    return modes;
  }

  Eigen::MatrixXd modal_damping_matrix(const Eigen::MatrixXd& mass,
                                       const Eigenmodes&      modes,
                                       const Eigen::VectorXd& zeta)
  {
    if (zeta.size() != modes.omega.size())
      throw std::invalid_argument("modal damping: one ratio per mode needed");
    // Phi^T C Phi = diag(2 zeta omega) with Phi^T M Phi = I gives C = (M Phi) diag (M Phi)^T.
    const Eigen::MatrixXd mphi = mass * modes.shapes;
    const Eigen::VectorXd c    = 2.0 * zeta.array() * modes.omega.array();
    Eigen::MatrixXd       damping = mphi * c.asDiagonal() * mphi.transpose();
    return 0.5 * (damping + damping.transpose()); // exact symmetry for the Cholesky of M + dt/2 C
  }

  ModalData project_modes(const LinearSystem&    system,
                          const Eigenmodes&      modes,
                          const Eigen::VectorXd& zeta,
                          const unsigned int     k)
  {
    if (k < 1 || k > modes.omega.size())
      reject_parameter("structure/modes", k, "must lie between 1 and the number of unknowns");
    if (zeta.size() != static_cast<Eigen::Index>(k))
      throw std::invalid_argument("modal projection: one damping ratio per kept mode needed");
    const auto phi = modes.shapes.leftCols(k);
    ModalData  d;
    d.model                 = system.model;
    d.omega                 = modes.omega.head(k);
    d.damping_ratio         = zeta;
    d.attachment            = system.attachment * phi;
    d.drive                 = phi.transpose() * system.drive;
    d.participation         = phi.transpose() * (system.mass * system.base_influence);
    d.attachment_rest_world = system.attachment_rest_world;
    d.validate();
    return d;
  }
} // namespace pdamp::fem
