#include "fem/modal_reduction.h"

namespace pdamp::fem
{
  LinearSystem modal_system(const ModalData& data)
  {
    data.validate();
    const Eigen::Index k = data.omega.size();
    LinearSystem       s;
    s.model     = data.model + "-modal";
    s.mass      = Eigen::MatrixXd::Identity(k, k);
    s.stiffness = data.omega.array().square().matrix().asDiagonal();
    s.damping   = (2.0 * data.damping_ratio.array() * data.omega.array()).matrix().asDiagonal();
    s.drive     = data.drive;
    s.attachment = data.attachment;
    // With M = I the modal participation Gamma = Phi^T M r is itself the influence vector.
    s.base_influence        = data.participation;
    s.attachment_rest_world = data.attachment_rest_world;
    return s;
  }
} // namespace pdamp::fem
