#include "fem/euler_bernoulli_beam.h"

#include "core/invalid_parameter.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  EulerBernoulliBeam::EulerBernoulliBeam(const BeamParameters& beam,
                                         const TipBody&        tip,
                                         const MassMatrix      mass_matrix)
    : beam_(beam)
    , tip_(tip)
    , n_elements_(beam.elements)
  {
    beam_.validate();
    tip_.validate();
    const double l     = beam.length / n_elements_;
    element_length_    = l;
    flexural_rigidity_ = beam.youngs_modulus * beam.width * beam.thickness * beam.thickness *
                         beam.thickness / 12.0;
    mass_per_length_ = beam.density * beam.width * beam.thickness;

    Eigen::Matrix4d ke;
    ke << 12, 6 * l, -12, 6 * l, //
      6 * l, 4 * l * l, -6 * l, 2 * l * l, //
      -12, -6 * l, 12, -6 * l, //
      6 * l, 2 * l * l, -6 * l, 4 * l * l;
    ke *= flexural_rigidity_ / (l * l * l);

    Eigen::Matrix4d me;
    if (mass_matrix == MassMatrix::consistent)
    {
      me << 156, 22 * l, 54, -13 * l, //
        22 * l, 4 * l * l, 13 * l, -3 * l * l, //
        54, 13 * l, 156, -22 * l, //
        -13 * l, -3 * l * l, -22 * l, 4 * l * l;
      me *= mass_per_length_ * l / 420.0;
    }
    else
    {
      // HRZ: diag(M_e) scaled by 420/312 so that 156 + 156 -> the element mass: 156/312 = 1/2,
      // 4 l^2/312 = l^2/78.
      me = Eigen::Vector4d(0.5, l * l / 78.0, 0.5, l * l / 78.0).asDiagonal();
      me *= mass_per_length_ * l;
    }

    // Global unknowns of node j are 2(j-1), 2(j-1)+1; node 0 (the clamp) has none.
    const Eigen::Index n = 2 * static_cast<Eigen::Index>(n_elements_);
    stiffness_           = Eigen::MatrixXd::Zero(n, n);
    mass_                = Eigen::MatrixXd::Zero(n, n);
    for (unsigned int e = 0; e < n_elements_; ++e)
    {
      const Eigen::Index first = 2 * static_cast<Eigen::Index>(e) - 2; // unknown of local dof 0
      for (Eigen::Index i = 0; i < 4; ++i)
        for (Eigen::Index j = 0; j < 4; ++j)
          if (first + i >= 0 && first + j >= 0)
          {
            stiffness_(first + i, first + j) += ke(i, j);
            mass_(first + i, first + j) += me(i, j);
          }
    }
    mass_.bottomRightCorner<2, 2>() += tip_.mass_matrix();
  }

  Eigen::VectorXd EulerBernoulliBeam::node_coordinates() const
  {
    return Eigen::VectorXd::LinSpaced(n_elements_ + 1, 0.0, beam_.length);
  }

  Eigen::VectorXd EulerBernoulliBeam::point_load(const double x) const
  {
    if (!(x > 0.0 && x <= beam_.length))
      reject_parameter("drive/location", x, "must lie in (0, beam/length]");
    const double l = element_length_;
    unsigned int e = static_cast<unsigned int>(x / l);
    if (e >= n_elements_)
      e = n_elements_ - 1;
    const double xi = x / l - e; // local coordinate in [0, 1]
    // Cubic Hermite shape functions (w1, theta1, w2, theta2).
    const double    xi2 = xi * xi, xi3 = xi2 * xi;
    Eigen::Vector4d nshape(1 - 3 * xi2 + 2 * xi3, l * (xi - 2 * xi2 + xi3), 3 * xi2 - 2 * xi3,
                           l * (xi3 - xi2));
    Eigen::VectorXd load  = Eigen::VectorXd::Zero(n_unknowns());
    const Eigen::Index first = 2 * static_cast<Eigen::Index>(e) - 2;
    for (Eigen::Index i = 0; i < 4; ++i)
      if (first + i >= 0)
        load[first + i] = nshape[i];
    return load;
  }

  Eigen::Matrix<double, 6, Eigen::Dynamic> EulerBernoulliBeam::attachment_map() const
  {
    Eigen::Matrix<double, 6, Eigen::Dynamic> a =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n_unknowns());
    a.rightCols<2>() = tip_.attachment_map();
    return a;
  }

  Eigen::Vector3d EulerBernoulliBeam::attachment_rest_world() const
  {
    return Eigen::Vector3d(beam_.length - tip_.setback, 0.0, tip_.height);
  }

  Eigen::VectorXd EulerBernoulliBeam::rigid_translation() const
  {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n_unknowns());
    for (unsigned int j = 0; j < n_elements_; ++j)
      r[2 * j] = 1.0;
    return r;
  }

  void EulerBernoulliBeam::nodal_values(const Eigen::VectorXd& q,
                                        Eigen::VectorXd&       w,
                                        Eigen::VectorXd&       theta) const
  {
    w     = Eigen::VectorXd::Zero(n_elements_ + 1);
    theta = Eigen::VectorXd::Zero(n_elements_ + 1);
    for (unsigned int j = 0; j < n_elements_; ++j)
    {
      w[j + 1]     = q[2 * j];
      theta[j + 1] = q[2 * j + 1];
    }
  }
} // namespace pdamp::fem
