#include "fem/solid/solid_explicit_structure.h"

#include "dem/invalid_parameter.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <sstream>
#include <stdexcept>
#include <utility>

namespace pdamp::fem
{
  namespace
  {
    constexpr double two_pi = 6.283185307179586476925286766559;
  }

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
    omega_max_   = std::sqrt(lambda_max);
    stable_step_ = 2.0 / omega_max_;

    v_old_.resize(n);
    rhs_.resize(n);
    set_state(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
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

  void SolidExplicitStructure::solve_step_mass(const double dt, Eigen::VectorXd& r) const
  {
    // Woodbury form of (M + dt/2 C)^-1 (solid_explicit_structure.h).
    const Eigen::VectorXd d = 0.5 * dt * modal_damping_;
    const Eigen::VectorXd g = d.array() / (1.0 + d.array());
    const Eigen::VectorXd p = s_.damped_shapes.transpose() * r;
    r                       = apply_mass_inverse(r);
    r.noalias() -= s_.damped_shapes * g.cwiseProduct(p);
  }

  double SolidExplicitStructure::drive_value(const double t) const
  {
    return drive_.amplitude * std::sin(two_pi * drive_.frequency * t);
  }

  void SolidExplicitStructure::set_state(const Eigen::VectorXd& displacement,
                                         const Eigen::VectorXd& velocity)
  {
    const Eigen::Index n = s_.stiffness.rows();
    if (displacement.size() != n || velocity.size() != n)
      throw std::invalid_argument("explicit solid: wrong number of unknowns in the state");
    if (pending_dt_ != 0.0)
      throw std::logic_error("SolidExplicitStructure::set_state: a step was begun by drift()");
    u_          = displacement;
    v_          = velocity;
    time_       = 0.0;
    time_carry_ = 0.0;
    n_steps_    = 0;
    drive_prev_  = drive_value(0.0);
    wrench_prev_ = wrench_;
    // Equilibrium at t = 0: M a = f - K u - C v, the full damping (not the step's) applies.
    Eigen::VectorXd f = drive_prev_ * s_.drive - s_.stiffness * u_ - damping_times(v_);
    f.tail<6>() += wrench_;
    a_                     = apply_mass_inverse(f);
    ledger_                = StructureEnergies{};
    ledger_.initial_stored = 0.5 * v_.dot(s_.lumped_mass * v_) + 0.5 * u_.dot(s_.stiffness * u_);
  }

  void SolidExplicitStructure::check_step(const double dt) const
  {
    if (!(dt > 0.0) || !std::isfinite(dt))
      reject_parameter("time/dt", dt, "must be positive and finite");
    if (dt > stable_step_)
    {
      std::ostringstream why;
      why.precision(6);
      why << "above the stable step " << stable_step_ << " s (2/omega_max, omega_max = "
          << omega_max_ << " rad/s by power iteration) of the " << s_.model << " structure";
      const std::string text = why.str();
      reject_parameter("time/dt", dt, text.c_str());
    }
  }

  void SolidExplicitStructure::step(const double dt)
  {
    drift(dt);
    kick();
  }

  void SolidExplicitStructure::drift(const double dt)
  {
    check_step(dt);
    if (pending_dt_ != 0.0)
      throw std::logic_error("SolidExplicitStructure::drift: the previous step was not kicked");
    v_old_ = v_;
    v_.noalias() += (0.5 * dt) * a_; // v*
    u_.noalias() += dt * v_;
    const double dt_c = dt - time_carry_; // compensated time sum, as linear_structure.cc
    pending_time_     = time_ + dt_c;
    time_carry_       = (pending_time_ - time_) - dt_c;
    pending_dt_       = dt;
  }

  void SolidExplicitStructure::kick()
  {
    if (pending_dt_ == 0.0)
      throw std::logic_error("SolidExplicitStructure::kick: no step begun by drift()");
    const double dt        = pending_dt_;
    const double t_new     = pending_time_;
    const double drive_new = drive_value(t_new);

    rhs_ = drive_new * s_.drive;
    rhs_.tail<6>() += wrench_;
    rhs_.noalias() -= s_.stiffness * u_;
    rhs_.noalias() -= damping_times(v_);
    solve_step_mass(dt, rhs_);
    a_ = rhs_;
    v_.noalias() += (0.5 * dt) * a_;

    // Ledger with the step-midpoint velocity (structure.h).
    const Eigen::VectorXd v_mid = 0.5 * (v_old_ + v_);
    ledger_.drive_work += dt * 0.5 * (drive_prev_ + drive_new) * s_.drive.dot(v_mid);
    ledger_.wrench_work += dt * 0.5 * (wrench_prev_ + wrench_).dot(v_mid.tail<6>());
    const Eigen::VectorXd p = mass_shapes_.transpose() * v_mid;
    ledger_.dissipated += dt * p.dot(modal_damping_.cwiseProduct(p));

    drive_prev_  = drive_new;
    wrench_prev_ = wrench_;
    time_        = t_new;
    pending_dt_  = 0.0;
    ++n_steps_;
  }

  CavityMotion SolidExplicitStructure::attachment_motion() const
  {
    const Eigen::Matrix<double, 6, 1> x = u_.tail<6>();
    // Between drift() and kick() v_ is the half-step velocity: predict v* + dt/2 a_n.
    const Eigen::Matrix<double, 6, 1> w =
      pending_dt_ == 0.0 ? Eigen::Matrix<double, 6, 1>(v_.tail<6>())
                         : Eigen::Matrix<double, 6, 1>(v_.tail<6>() + (0.5 * pending_dt_) * a_.tail<6>());
    CavityMotion motion;
    motion.position_world         = s_.rest_world + x.head<3>();
    motion.velocity_world         = w.head<3>();
    motion.angular_velocity_world = w.tail<3>();
    // Small rotation made orthonormal, as linear_structure.cc.
    const Eigen::Vector3d rotation = x.tail<3>();
    const double          angle    = rotation.norm();
    if (angle > 0.0)
      motion.rotation_world = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
    return motion;
  }

  void SolidExplicitStructure::apply_wrench(const CavityWrench& wrench)
  {
    // The body unknowns are the attachment itself: the generalised load is the wrench.
    wrench_ << wrench.force_world, wrench.moment_world;
  }

  void SolidExplicitStructure::set_drive(const HarmonicDrive& drive)
  {
    if (!std::isfinite(drive.amplitude))
      reject_parameter("drive/force", drive.amplitude, "must be finite");
    if (!(drive.frequency >= 0.0) || !std::isfinite(drive.frequency))
      reject_parameter("drive/frequency", drive.frequency, "must be finite and not negative");
    drive_ = drive;
  }

  StructureEnergies SolidExplicitStructure::energies() const
  {
    StructureEnergies e = ledger_;
    e.kinetic           = 0.5 * v_.dot(s_.lumped_mass * v_);
    e.strain            = 0.5 * u_.dot(s_.stiffness * u_);
    return e;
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
