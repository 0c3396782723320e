#include "fem/linear_structure.h"

#include "dem/invalid_parameter.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pdamp::fem
{
  namespace
  {
    constexpr double two_pi = 6.283185307179586476925286766559;
  } // namespace

  LinearStructure::LinearStructure(LinearSystem system)
    : system_(std::move(system))
  {
    system_.validate();
    const Eigen::Index n = system_.mass.rows();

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
    omega_max_   = std::sqrt(lambda_max);
    stable_step_ = 2.0 / omega_max_;

    wrench_load_      = Eigen::VectorXd::Zero(n);
    wrench_load_prev_ = Eigen::VectorXd::Zero(n);
    v_old_.resize(n);
    rhs_.resize(n);
    v_mid_.resize(n);
    set_state(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
  }

  double LinearStructure::drive_value(const double t) const
  {
    return drive_.amplitude * std::sin(two_pi * drive_.frequency * t);
  }

  void LinearStructure::set_state(const Eigen::VectorXd& displacement,
                                  const Eigen::VectorXd& velocity)
  {
    const Eigen::Index n = system_.mass.rows();
    if (displacement.size() != n || velocity.size() != n)
      throw std::invalid_argument("structure state of model '" + system_.model +
                                  "': wrong number of unknowns");
    u_       = displacement;
    v_       = velocity;
    time_       = 0.0;
    time_carry_ = 0.0;
    n_steps_    = 0;

    // Equilibrium at t = 0 fixes a_0, so that the first step is already second order.
    drive_prev_       = drive_value(0.0);
    wrench_load_prev_ = wrench_load_;
    const Eigen::VectorXd f = system_.drive * drive_prev_ + wrench_load_ -
                              system_.stiffness * u_ - system_.damping * v_;
    a_ = system_.mass.llt().solve(f);

    ledger_                = StructureEnergies{};
    ledger_.initial_stored = 0.5 * v_.dot(system_.mass * v_) + 0.5 * u_.dot(system_.stiffness * u_);
  }

  void LinearStructure::check_step(const double dt) const
  {
    if (!(dt > 0.0) || !std::isfinite(dt))
      reject_parameter("time/dt", dt, "must be positive and finite");
    if (dt > stable_step_)
    {
      std::ostringstream why;
      why.precision(6);
      why << "above the stable step " << stable_step_ << " s (2/omega_max, omega_max = "
          << omega_max_ << " rad/s) of the " << system_.model << " structure";
      const std::string text = why.str();
      reject_parameter("time/dt", dt, text.c_str());
    }
  }

  void LinearStructure::factorise(const double dt)
  {
    // (M + dt/2 C) is symmetric positive definite; its inverse is formed once per step size so
    // that a step costs matrix-vector products only.
    const Eigen::MatrixXd lhs = system_.mass + 0.5 * dt * system_.damping;
    step_inverse_ = lhs.llt().solve(Eigen::MatrixXd::Identity(lhs.rows(), lhs.cols()));
    factor_dt_    = dt;
  }

  void LinearStructure::step(const double dt)
  {
    drift(dt);
    kick();
  }

  void LinearStructure::drift(const double dt)
  {
    check_step(dt);
    if (pending_dt_ != 0.0)
      throw std::logic_error("LinearStructure::drift: the previous step was not kicked");
    if (dt != factor_dt_)
      factorise(dt);

    v_old_ = v_;
    v_.noalias() += (0.5 * dt) * a_; // v*
    u_.noalias() += dt * v_;
    // Compensated (Kahan) sum: 10^7 steps of a plain sum would shift the drive phase.
    const double dt_c = dt - time_carry_;
    pending_time_     = time_ + dt_c;
    time_carry_       = (pending_time_ - time_) - dt_c;
    pending_dt_       = dt;
  }

  void LinearStructure::kick()
  {
    if (pending_dt_ == 0.0)
      throw std::logic_error("LinearStructure::kick: no step begun by drift()");
    const double dt        = pending_dt_;
    const double t_new     = pending_time_;
    const double drive_new = drive_value(t_new);

    rhs_ = drive_new * system_.drive + wrench_load_;
    rhs_.noalias() -= system_.stiffness * u_;
    rhs_.noalias() -= system_.damping * v_;
    a_.noalias() = step_inverse_ * rhs_;
    v_.noalias() += (0.5 * dt) * a_;

    // Ledger with the step-midpoint velocity (structure.h): the residual is then exactly the
    // scheme's O(dt^2) term (dt^2/4) u_mid^T K (a_{n+1} - a_n).
    v_mid_ = 0.5 * (v_old_ + v_);
    ledger_.drive_work += dt * 0.5 * (drive_prev_ + drive_new) * system_.drive.dot(v_mid_);
    ledger_.wrench_work += dt * 0.5 * (wrench_load_prev_ + wrench_load_).dot(v_mid_);
    rhs_.noalias() = system_.damping * v_mid_;
    ledger_.dissipated += dt * v_mid_.dot(rhs_);

    drive_prev_       = drive_new;
    wrench_load_prev_ = wrench_load_;
    time_             = t_new;
    pending_dt_       = 0.0;
    ++n_steps_;
  }

  CavityMotion LinearStructure::attachment_motion() const
  {
    const Eigen::Matrix<double, 6, 1> x = system_.attachment * u_;
    // Between drift() and kick() v_ is the half-step velocity: predict v_{n+1} = v* + dt/2 a_n.
    const Eigen::Matrix<double, 6, 1> w =
      pending_dt_ == 0.0 ? Eigen::Matrix<double, 6, 1>(system_.attachment * v_)
                         : Eigen::Matrix<double, 6, 1>(system_.attachment * (v_ + (0.5 * pending_dt_) * a_));
    CavityMotion motion;
    motion.position_world         = system_.attachment_rest_world + x.head<3>();
    motion.velocity_world         = w.head<3>();
    motion.angular_velocity_world = w.tail<3>();
    // The models are linear (small rotations); the rotation vector is turned into a proper
    // rotation so that the DEM walls stay orthonormal. The difference is O(theta^2).
    const Eigen::Vector3d rotation = x.tail<3>();
    const double          angle    = rotation.norm();
    if (angle > 0.0)
      motion.rotation_world = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
    return motion;
  }

  void LinearStructure::apply_wrench(const CavityWrench& wrench)
  {
    Eigen::Matrix<double, 6, 1> w;
    w << wrench.force_world, wrench.moment_world;
    // Virtual work: delta W = w . (A delta q), so the generalised load is A^T w.
    wrench_load_.noalias() = system_.attachment.transpose() * w;
  }

  void LinearStructure::set_drive(const HarmonicDrive& drive)
  {
    if (!std::isfinite(drive.amplitude))
      reject_parameter("drive/force", drive.amplitude, "must be finite");
    if (!(drive.frequency >= 0.0) || !std::isfinite(drive.frequency))
      reject_parameter("drive/frequency", drive.frequency, "must be finite and not negative");
    drive_ = drive;
  }

  double LinearStructure::tip_displacement() const { return system_.attachment.row(2).dot(u_); }

  double LinearStructure::tip_acceleration() const { return system_.attachment.row(2).dot(a_); }

  StructureEnergies LinearStructure::energies() const
  {
    StructureEnergies e = ledger_;
    e.kinetic           = 0.5 * v_.dot(system_.mass * v_);
    e.strain            = 0.5 * u_.dot(system_.stiffness * u_);
    return e;
  }

  void LinearStructure::node_deflections(Eigen::VectorXd& x, Eigen::VectorXd& w) const
  {
    x = system_.node_x;
    if (system_.node_deflection.size() == 0)
      w.resize(0);
    else
      w = system_.node_deflection * u_;
  }

  std::complex<double> LinearStructure::tip_receptance(const double frequency) const
  {
    // Steady state of M u'' + C u' + K u = b Im(e^{i Omega t}): u = Im(U e^{i Omega t}) with
    // (K - Omega^2 M + i Omega C) U = b, and the tip is row 2 of A.
    const double          omega = two_pi * frequency;
    const Eigen::MatrixXcd z =
      system_.stiffness.cast<std::complex<double>>() -
      (omega * omega) * system_.mass.cast<std::complex<double>>() +
      std::complex<double>(0.0, omega) * system_.damping.cast<std::complex<double>>();
    const Eigen::VectorXcd u = z.partialPivLu().solve(system_.drive.cast<std::complex<double>>());
    return system_.attachment.row(2).cast<std::complex<double>>().dot(u);
  }
} // namespace pdamp::fem
