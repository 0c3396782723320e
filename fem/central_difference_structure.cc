#include "fem/central_difference_structure.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pdamp::fem
{
  void CentralDifferenceStructure::start(const Eigen::Index n_unknowns, const double omega_max,
                                         std::string omega_max_basis)
  {
    omega_max_       = omega_max;
    omega_max_basis_ = std::move(omega_max_basis);
    checked_dt_      = std::numeric_limits<double>::quiet_NaN();
    wrench_load_      = Eigen::VectorXd::Zero(n_unknowns);
    wrench_load_prev_ = Eigen::VectorXd::Zero(n_unknowns);
    v_old_.resize(n_unknowns);
    rhs_.resize(n_unknowns);
    v_mid_.resize(n_unknowns);
    load_sum_.resize(n_unknowns);
    set_state(Eigen::VectorXd::Zero(n_unknowns), Eigen::VectorXd::Zero(n_unknowns));
  }

  double CentralDifferenceStructure::phase_at(const double t) const
  {
    return phase_switch_ + two_pi * drive_.frequency * (t - time_switch_);
  }

  double CentralDifferenceStructure::drive_value(const double t) const
  {
    return drive_.amplitude * std::sin(phase_at(t));
  }

  void CentralDifferenceStructure::set_state(const Eigen::VectorXd& displacement,
                                             const Eigen::VectorXd& velocity)
  {
    const Eigen::Index n = wrench_load_.size();
    if (displacement.size() != n || velocity.size() != n)
      throw std::invalid_argument("structure state of model '" + model() +
                                  "': wrong number of unknowns");
    if (pending_dt_ != 0.0)
      throw std::logic_error("structure set_state: a step was begun by drift() and not kicked");
    u_          = displacement;
    v_          = velocity;
    time_       = 0.0;
    time_carry_ = 0.0;
    n_steps_    = 0;
    phase_switch_ = 0.0;
    time_switch_  = 0.0;

    // Equilibrium at t = 0 fixes a_0, so that the first step is already second order.
    drive_prev_       = drive_value(0.0);
    wrench_load_prev_ = wrench_load_;
    rhs_              = drive_vector() * drive_prev_ + wrench_load_;
    subtract_internal_force(u_, v_, rhs_);
    solve_mass(rhs_, a_);

    ledger_                = StructureEnergies{};
    ledger_.initial_stored = kinetic_energy(v_) + strain_energy(u_);
  }

  void CentralDifferenceStructure::start_from_equilibrium(const bool harmonic, const double carried_mass)
  {
    if (!(carried_mass >= 0.0) || !std::isfinite(carried_mass))
      reject_parameter("carried mass", carried_mass, "must be finite and not negative");
    // The held wrench (a settled fill's weight and moment) as a static load: without it the
    // first step would apply it as a step load and ring the structure at f1 (measured: 4.7 um
    // at the tip for the paper's fill, the size of the off-resonance responses).
    Eigen::VectorXd u = solve_dynamic_stiffness(0.0, 0.0, wrench_load_).real();
    Eigen::VectorXd v = Eigen::VectorXd::Zero(u.size());
    if (harmonic)
    {
      if (!(drive_.frequency > 0.0))
        reject_parameter("drive/frequency", drive_.frequency, "must be positive for a steady start");
      // F sin(Omega t) = Im(F e^{i Omega t}): u = Im(U e^{i Omega t}), so u(0) = Im U and
      // u'(0) = Omega Re U.
      const double           omega = two_pi * drive_.frequency;
      const Eigen::VectorXcd U     = solve_dynamic_stiffness(omega, carried_mass, drive_vector() * drive_.amplitude);
      u += U.imag();
      v = omega * U.real();
    }
    set_state(u, v);
  }

  void CentralDifferenceStructure::check_step(const double dt) const
  {
    if (!(dt > 0.0) || !std::isfinite(dt))
      reject_parameter("time/dt", dt, "must be positive and finite");
    if (dt > stable_step())
    {
      std::ostringstream why;
      why.precision(6);
      why << "above the stable step " << stable_step() << " s (2/omega_max, omega_max = "
          << omega_max_ << " rad/s" << (omega_max_basis_.empty() ? "" : " ") << omega_max_basis_
          << ") of the " << model() << " structure";
      const std::string text = why.str();
      reject_parameter("time/dt", dt, text.c_str());
    }
  }

  void CentralDifferenceStructure::step(const double dt)
  {
    drift(dt);
    kick();
  }

  void CentralDifferenceStructure::drift(const double dt)
  {
    if (dt != checked_dt_) // a run's steps are all alike: check each size once
    {
      check_step(dt);
      checked_dt_ = dt;
    }
    if (pending_dt_ != 0.0)
      throw std::logic_error("structure drift: the previous step was not kicked");

    // One pass over the unknowns (the same arithmetic as the vector expressions
    // v_old = v, v += dt/2 a, u += dt v): for the lumped model's single unknown, each dynamic-size
    // expression cost more in its setup than in its arithmetic.
    const Eigen::Index n    = u_.size();
    const double       half = 0.5 * dt;
    double* const      u = u_.data();
    double* const      v = v_.data();
    double* const      v_old = v_old_.data();
    const double*      a = a_.data();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      v_old[i] = v[i];
      v[i] += half * a[i]; // v*
      u[i] += dt * v[i];
    }
    // Compensated (Kahan) sum: 10^7 steps of a plain sum would shift the drive phase.
    const double dt_c = dt - time_carry_;
    pending_time_     = time_ + dt_c;
    time_carry_       = (pending_time_ - time_) - dt_c;
    pending_dt_       = dt;
  }

  void CentralDifferenceStructure::kick()
  {
    if (pending_dt_ == 0.0)
      throw std::logic_error("structure kick: no step begun by drift()");
    const double dt        = pending_dt_;
    const double t_new     = pending_time_;
    const double drive_new = drive_value(t_new);

    // Loops over the unknowns rather than vector expressions, as in drift().
    const Eigen::Index  n      = u_.size();
    const double* const d      = drive_vector().data();
    const double* const w      = wrench_load_.data();
    double* const       w_prev = wrench_load_prev_.data();
    double* const       rhs    = rhs_.data();
    for (Eigen::Index i = 0; i < n; ++i)
      rhs[i] = drive_new * d[i] + w[i];
    subtract_internal_force(u_, v_, rhs_);
    solve_step_mass(dt, rhs_, a_);

    // Ledger with the step-midpoint velocity (structure.h): the residual is then exactly the
    // scheme's O(dt^2) term (dt^2/4) u_mid^T K (a_{n+1} - a_n).
    const double  half  = 0.5 * dt;
    double* const v     = v_.data();
    double* const v_mid = v_mid_.data();
    double* const sum   = load_sum_.data();
    const double* a     = a_.data();
    const double* v_old = v_old_.data();
    double        drive_power = 0.0; // d . v_mid
    for (Eigen::Index i = 0; i < n; ++i)
    {
      v[i] += half * a[i];
      v_mid[i] = 0.5 * (v_old[i] + v[i]);
      drive_power += d[i] * v_mid[i];
      sum[i]    = w_prev[i] + w[i];
      w_prev[i] = w[i];
    }
    ledger_.drive_work += dt * 0.5 * (drive_prev_ + drive_new) * drive_power;
    ledger_.wrench_work += dt * 0.5 * wrench_load_power(load_sum_, v_mid_);
    ledger_.dissipated += dt * damping_power(v_mid_);

    drive_prev_ = drive_new;
    time_       = t_new;
    pending_dt_ = 0.0;
    ++n_steps_;
  }

  CavityMotion CentralDifferenceStructure::attachment_motion() const
  {
    CavityMotion motion = attachment_pose();
    // Between drift() and kick() v_ is the half-step velocity: predict v_{n+1} = v* + dt/2 a_n.
    const Vector6d w = pending_dt_ == 0.0 ? attachment_of(v_)
                                          : attachment_of(v_ + (0.5 * pending_dt_) * a_);
    motion.velocity_world         = w.head<3>();
    motion.angular_velocity_world = w.tail<3>();
    return motion;
  }

  CavityMotion CentralDifferenceStructure::attachment_pose() const
  {
    const Vector6d x = attachment_of(u_);
    CavityMotion   motion;
    motion.position_world = attachment_rest_world() + x.head<3>();
    // The models are linear (small rotations); the rotation vector is turned into a proper
    // rotation so that the DEM walls stay orthonormal. The difference is O(theta^2).
    const Eigen::Vector3d rotation = x.tail<3>();
    if (rotation.squaredNorm() > 0.0) // the lumped model's cavity never turns: no square root there
    {
      const double angle    = rotation.norm();
      motion.rotation_world = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
    }
    return motion;
  }

  void CentralDifferenceStructure::apply_wrench(const CavityWrench& wrench)
  {
    Vector6d w;
    w << wrench.force_world, wrench.moment_world;
    wrench_load(w, wrench_load_);
  }

  void CentralDifferenceStructure::set_drive(const HarmonicDrive& drive)
  {
    if (!std::isfinite(drive.amplitude))
      reject_parameter("drive/force", drive.amplitude, "must be finite");
    if (!(drive.frequency >= 0.0) || !std::isfinite(drive.frequency))
      reject_parameter("drive/frequency", drive.frequency, "must be finite and not negative");
    // The phase runs on through the change (a jump would start a transient of up to twice the
    // steady amplitude at each point of a continuation sweep).
    phase_switch_ = std::fmod(phase_at(time_), two_pi);
    time_switch_  = time_;
    drive_        = drive;
  }

  void CentralDifferenceStructure::checkpoint(StateArchive& a)
  {
    // Every model keeps its state here; its operators (and a step factorisation, formed again
    // for the same step with the same bits) come from the case.
    a.expect_equal(model(), "structure/model");
    a.expect_equal(u_.size(), "number of structure unknowns");
    a.expect_equal(omega_max_, "structure's largest natural frequency");
    a(u_, v_, a_, wrench_load_, wrench_load_prev_, drive_prev_, drive_, phase_switch_, time_switch_, v_old_, rhs_,
      v_mid_, load_sum_, time_, pending_dt_, checked_dt_, pending_time_, time_carry_, n_steps_, ledger_);
  }

  StructureEnergies CentralDifferenceStructure::energies() const
  {
    StructureEnergies e = ledger_;
    e.kinetic           = kinetic_energy(v_);
    e.strain            = strain_energy(u_);
    return e;
  }

  AttachmentReceptance CentralDifferenceStructure::attachment_receptance(const double frequency) const
  {
    using Complex      = std::complex<double>;
    const double omega = two_pi * frequency;
    const auto   motion = [this](const Eigen::VectorXcd& u) {
      return Eigen::Matrix<Complex, 6, 1>(attachment_of(u.real()).cast<Complex>() +
                                          Complex(0.0, 1.0) * attachment_of(u.imag()).cast<Complex>());
    };
    AttachmentReceptance r;
    r.drive = motion(solve_dynamic_stiffness(omega, 0.0, drive_vector()));
    Eigen::VectorXd load(u_.size());
    for (int k = 0; k < 6; ++k)
    {
      wrench_load(Vector6d::Unit(k), load);
      r.wrench.col(k) = motion(solve_dynamic_stiffness(omega, 0.0, load));
    }
    return r;
  }
} // namespace pdamp::fem
