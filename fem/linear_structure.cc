#include "fem/linear_structure.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace pdamp::fem
{
  LinearStructure::LinearStructure(LinearSystem system)
    : system_(std::move(system))
  {
    system_.validate();

    // omega_max^2 is the largest eigenvalue of K phi = lambda M phi; the solver also checks
    // that M is positive definite (its Cholesky factor fails otherwise).
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      system_.stiffness, system_.mass, Eigen::EigenvaluesOnly | Eigen::Ax_lBx);
    if (eig.info() != Eigen::Success)
      throw std::invalid_argument("structure system of model '" + system_.model +
                                  "': mass matrix not positive definite");
    const double lambda_max = eig.eigenvalues().maxCoeff();
    if (!(lambda_max > 0.0))
      throw std::invalid_argument("structure system of model '" + system_.model +
                                  "': stiffness matrix not positive definite");
    damping_force_.resize(system_.mass.rows());
    small_  = system_.mass.rows() <= small_size;
    single_ = system_.mass.rows() == 1;
    start(system_.mass.rows(), std::sqrt(lambda_max), "");
  }

  void LinearStructure::subtract_internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                                Eigen::VectorXd& r) const
  {
    if (single_)
    {
      r[0] -= system_.stiffness(0, 0) * u[0];
      r[0] -= system_.damping(0, 0) * v[0];
      return;
    }
    if (small_)
    {
      r.noalias() -= system_.stiffness.lazyProduct(u);
      r.noalias() -= system_.damping.lazyProduct(v);
      return;
    }
    r.noalias() -= system_.stiffness * u;
    r.noalias() -= system_.damping * v;
  }

  void LinearStructure::solve_mass(const Eigen::VectorXd& r, Eigen::VectorXd& a) const
  {
    a = system_.mass.llt().solve(r);
  }

  void LinearStructure::solve_step_mass(const double dt, const Eigen::VectorXd& r, Eigen::VectorXd& a)
  {
    // (M + dt/2 C) is symmetric positive definite; its inverse is formed once per step size so
    // that a step costs matrix-vector products only.
    if (dt != factor_dt_)
    {
      const Eigen::MatrixXd lhs = system_.mass + 0.5 * dt * system_.damping;
      step_inverse_ = lhs.llt().solve(Eigen::MatrixXd::Identity(lhs.rows(), lhs.cols()));
      factor_dt_    = dt;
    }
    if (single_)
      a[0] = step_inverse_(0, 0) * r[0];
    else if (small_)
      a.noalias() = step_inverse_.lazyProduct(r);
    else
      a.noalias() = step_inverse_ * r;
  }

  double LinearStructure::damping_power(const Eigen::VectorXd& v) const
  {
    if (single_)
      return v[0] * (system_.damping(0, 0) * v[0]);
    if (small_)
      damping_force_.noalias() = system_.damping.lazyProduct(v);
    else
      damping_force_.noalias() = system_.damping * v;
    return v.dot(damping_force_);
  }

  double LinearStructure::kinetic_energy(const Eigen::VectorXd& v) const
  {
    return 0.5 * v.dot(system_.mass * v);
  }

  double LinearStructure::strain_energy(const Eigen::VectorXd& u) const
  {
    return 0.5 * u.dot(system_.stiffness * u);
  }

  void LinearStructure::wrench_load(const Vector6d& wrench, Eigen::VectorXd& load) const
  {
    // Virtual work: delta W = w . (A delta q), so the generalised load is A^T w.
    if (single_)
    {
      const auto a = system_.attachment.col(0);
      load[0]      = ((((a[0] * wrench[0] + a[1] * wrench[1]) + a[2] * wrench[2]) + a[3] * wrench[3]) +
                 a[4] * wrench[4]) +
                a[5] * wrench[5];
    }
    else if (small_)
      load.noalias() = system_.attachment.transpose().lazyProduct(wrench);
    else
      load.noalias() = system_.attachment.transpose() * wrench;
  }

  Vector6d LinearStructure::attachment_of(const Eigen::VectorXd& q) const
  {
    if (single_)
      return system_.attachment.col(0) * q[0];
    if (small_)
      return system_.attachment.lazyProduct(q);
    return system_.attachment * q;
  }

  double LinearStructure::tip_component(const Eigen::VectorXd& q) const
  {
    if (single_)
      return system_.attachment(2, 0) * q[0];
    return system_.attachment.row(2).dot(q);
  }

  void LinearStructure::node_deflections(Eigen::VectorXd& x, Eigen::VectorXd& w) const
  {
    x = system_.node_x;
    if (system_.node_deflection.size() == 0)
      w.resize(0);
    else
      w = system_.node_deflection * displacement();
  }

  Eigen::VectorXcd LinearStructure::solve_dynamic_stiffness(const double omega, const double carried_mass,
                                                            const Eigen::VectorXd& load) const
  {
    using Complex = std::complex<double>;
    const auto      translation = system_.attachment.topRows<3>();
    const Eigen::MatrixXd mass  = system_.mass + carried_mass * translation.transpose() * translation;
    const Eigen::MatrixXcd z    = system_.stiffness.cast<Complex>() - (omega * omega) * mass.cast<Complex>() +
                               Complex(0.0, omega) * system_.damping.cast<Complex>();
    Eigen::FullPivLU<Eigen::MatrixXcd> lu(z);
    if (!lu.isInvertible())
      reject_parameter("drive/frequency", omega / two_pi, "is an undamped natural frequency of the structure");
    return lu.solve(load.cast<Complex>());
  }

  std::complex<double> LinearStructure::tip_receptance(const double frequency) const
  {
    // Steady state of M u'' + C u' + K u = b Im(e^{i Omega t}): u = Im(U e^{i Omega t}) with
    // (K - Omega^2 M + i Omega C) U = b, and the tip is row 2 of A.
    const Eigen::VectorXcd u = solve_dynamic_stiffness(two_pi * frequency, 0.0, system_.drive);
    return system_.attachment.row(2).cast<std::complex<double>>().dot(u);
  }
} // namespace pdamp::fem
