#include "fem/solid/solid_explicit_structure.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <sstream>
#include <stdexcept>
#include <utility>

namespace pdamp::fem
{
  SolidExplicitStructure::SolidExplicitStructure(SolidExplicitSetup setup)
    : s_(std::move(setup))
  {
    const Eigen::Index n = s_.stiffness.rows();
    const Eigen::Index b = s_.body_index;
    if (s_.lumped_mass.rows() != n || s_.drive.size() != n || b + 6 != n ||
        s_.damped_shapes.rows() != n || s_.damped_shapes.cols() != s_.damped_omega.size() ||
        s_.damping_ratio.size() != s_.damped_omega.size())
      throw std::invalid_argument("explicit solid: matrix and map sizes disagree");

    // Split the lumped mass into its diagonal and the body block (solid_explicit_structure.h).
    inverse_diagonal_ = Eigen::VectorXd::Zero(n);
    Eigen::Matrix<double, 6, 6> block = Eigen::Matrix<double, 6, 6>::Zero();
    for (int col = 0; col < s_.lumped_mass.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(s_.lumped_mass, col); it; ++it)
      {
        if (it.row() >= b && it.col() >= b)
          block(it.row() - b, it.col() - b) = it.value();
        else if (it.row() == it.col())
          inverse_diagonal_[it.row()] = 1.0 / it.value();
        else if (it.value() != 0.0)
          throw std::invalid_argument("explicit solid: lumped mass not diagonal off the body");
      }
    if (!(inverse_diagonal_.head(b).minCoeff() > 0.0))
      throw std::invalid_argument("explicit solid: lumped mass has a non-positive entry");
    const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(block);
    if (llt.info() != Eigen::Success)
      throw std::invalid_argument("explicit solid: cavity body mass not positive definite");
    body_inverse_ = llt.solve(Eigen::Matrix<double, 6, 6>::Identity());

    mass_shapes_   = s_.lumped_mass * s_.damped_shapes;
    modal_damping_ = 2.0 * s_.damping_ratio.cwiseProduct(s_.damped_omega);

    const double lambda_max = power_iteration_lambda_max(
      s_.stiffness, [this](const Eigen::VectorXd& r) { return apply_mass_inverse(r); },
      s_.lumped_mass, power_iterations_);
    start(n, std::sqrt(lambda_max), "by power iteration");
  }

  Eigen::VectorXd SolidExplicitStructure::apply_mass_inverse(const Eigen::VectorXd& r) const
  {
    Eigen::VectorXd a = inverse_diagonal_.cwiseProduct(r);
    a.tail<6>()       = body_inverse_ * r.tail<6>();
    return a;
  }

  Eigen::VectorXd SolidExplicitStructure::damping_times(const Eigen::VectorXd& v) const
  {
    return mass_shapes_ * modal_damping_.cwiseProduct(mass_shapes_.transpose() * v);
  }

  void SolidExplicitStructure::subtract_internal_force(const Eigen::VectorXd& u,
                                                       const Eigen::VectorXd& v,
                                                       Eigen::VectorXd&       r) const
  {
    r.noalias() -= s_.stiffness * u;
    r.noalias() -= damping_times(v);
  }

  void SolidExplicitStructure::solve_mass(const Eigen::VectorXd& r, Eigen::VectorXd& a) const
  {
    a = apply_mass_inverse(r);
  }

  void SolidExplicitStructure::solve_step_mass(const double dt, const Eigen::VectorXd& r,
                                               Eigen::VectorXd& a)
  {
    // Woodbury form of (M + dt/2 C)^-1 (solid_explicit_structure.h).
    const Eigen::VectorXd d = 0.5 * dt * modal_damping_;
    const Eigen::VectorXd g = d.array() / (1.0 + d.array());
    const Eigen::VectorXd p = s_.damped_shapes.transpose() * r;
    a                       = apply_mass_inverse(r);
    a.noalias() -= s_.damped_shapes * g.cwiseProduct(p);
  }

  double SolidExplicitStructure::damping_power(const Eigen::VectorXd& v) const
  {
    const Eigen::VectorXd p = mass_shapes_.transpose() * v;
    return p.dot(modal_damping_.cwiseProduct(p));
  }

  Eigen::VectorXcd SolidExplicitStructure::solve_dynamic_stiffness(const double omega, const double carried_mass,
                                                                   const Eigen::VectorXd& load) const
  {
    // Z = A + P D P^T with A = K - W^2 (M + m E) (real, sparse; E: the body's translations),
    // P = M Phi_d and D = i W diag(c): by Woodbury Z^-1 L = y - Y D (I + P^T Y D)^-1 P^T y,
    // y = A^-1 L, Y = A^-1 P (one factorisation, k + 1 solves, a k x k complex system).
    using Complex                 = std::complex<double>;
    Eigen::SparseMatrix<double> a = s_.stiffness - (omega * omega) * s_.lumped_mass;
    for (unsigned int k = 0; k < 3; ++k)
      a.coeffRef(s_.body_index + k, s_.body_index + k) -= omega * omega * carried_mass;
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
    if (ldlt.info() != Eigen::Success)
      reject_parameter("drive/frequency", omega / two_pi, "is a natural frequency of the solid");
    const Eigen::VectorXd y = ldlt.solve(load);
    if (omega == 0.0 || modal_damping_.size() == 0)
      return y.cast<Complex>();
    const Eigen::MatrixXd  Y = ldlt.solve(mass_shapes_);
    const Eigen::VectorXcd d = Complex(0.0, omega) * modal_damping_.cast<Complex>();
    const Eigen::MatrixXcd small =
      Eigen::MatrixXcd::Identity(d.size(), d.size()) + (mass_shapes_.transpose() * Y).cast<Complex>() * d.asDiagonal();
    const Eigen::VectorXcd z = small.partialPivLu().solve((mass_shapes_.transpose() * y).cast<Complex>());
    return y.cast<Complex>() - Y.cast<Complex>() * d.cwiseProduct(z);
  }

  double SolidExplicitStructure::kinetic_energy(const Eigen::VectorXd& v) const
  {
    return 0.5 * v.dot(s_.lumped_mass * v);
  }

  double SolidExplicitStructure::strain_energy(const Eigen::VectorXd& u) const
  {
    return 0.5 * u.dot(s_.stiffness * u);
  }

  void SolidExplicitStructure::wrench_load(const Vector6d& wrench, Eigen::VectorXd& load) const
  {
    // The body unknowns are the attachment itself: the generalised load is the wrench there.
    load.setZero();
    load.tail<6>() = wrench;
  }

  std::complex<double> SolidExplicitStructure::tip_receptance(const double frequency) const
  {
    // U = A^-1 b + sum_i phi_i (phi_i^T b) [1/(w_i^2 - W^2 + i W c_i) - 1/(w_i^2 - W^2)],
    // A = K - W^2 M: C acts only on the damped modes, which A maps onto themselves.
    const double                omega = two_pi * frequency;
    Eigen::SparseMatrix<double> a     = s_.stiffness - (omega * omega) * s_.lumped_mass;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
    if (ldlt.info() != Eigen::Success)
      reject_parameter("drive/frequency", frequency, "is a natural frequency of the solid");
    const Eigen::VectorXd u0  = ldlt.solve(s_.drive);
    std::complex<double>  tip = u0[s_.body_index + 2];
    for (Eigen::Index i = 0; i < s_.damped_omega.size(); ++i)
    {
      const double w2 = s_.damped_omega[i] * s_.damped_omega[i];
      const double pb = s_.damped_shapes.col(i).dot(s_.drive);
      const double pc = s_.damped_shapes(s_.body_index + 2, i);
      const std::complex<double> damped(w2 - omega * omega, omega * modal_damping_[i]);
      tip += pc * pb * (1.0 / damped - 1.0 / (w2 - omega * omega));
    }
    return tip;
  }
} // namespace pdamp::fem
