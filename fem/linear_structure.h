#pragma once
/**
 * @file linear_structure.h
 * @brief Explicit central-difference stepping of a LinearSystem: the Structure that the lumped,
 * Euler-Bernoulli and modal models all are.
 *
 * Scheme: Newmark beta = 0, gamma = 1/2 written as velocity Verlet (Hughes, The Finite Element
 * Method, sec. 9.1.3):
 *   v* = v_n + dt/2 a_n,  u_{n+1} = u_n + dt v*,
 *   (M + dt/2 C) a_{n+1} = f_{n+1} - K u_{n+1} - C v*,  v_{n+1} = v* + dt/2 a_{n+1},
 * i.e. the classical central difference with the damping term C (u_{n+1} - u_{n-1}) / (2 dt).
 * It is second order, and for gamma = 1/2 its stability limit omega_max dt <= 2 does not depend
 * on the damping (Hughes sec. 9.1.2: Omega_crit = 1/sqrt(gamma/2 - beta) when gamma = 1/2), so stable_step() = 2 / omega_max from the generalised
 * eigenproblem K phi = omega^2 M phi. At omega_max dt = 2 the highest mode grows linearly, so a
 * step is accepted only up to 2 / omega_max and refused above.
 */
#include "fem/linear_system.h"
#include "fem/structure.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  /** @brief A LinearSystem as a Structure (dense matrices; cost O(n^2) per step). */
  class LinearStructure : public Structure
  {
  public:
    /**
     * @brief Take the system and start at rest, unloaded, at t = 0.
     * @param[in] system matrices and maps; validated here (std::invalid_argument)
     */
    explicit LinearStructure(LinearSystem system);

    std::string          model() const override { return system_.model; }
    unsigned int         n_unknowns() const override { return system_.n_unknowns(); }
    double               stable_step() const override { return stable_step_; }
    double               time() const override { return time_; }
    void                 step(double dt) override;
    void                 drift(double dt) override;
    void                 kick() override;
    CavityMotion         attachment_motion() const override;
    void                 apply_wrench(const CavityWrench& wrench) override;
    void                 set_drive(const HarmonicDrive& drive) override;
    double               tip_displacement() const override;
    double               tip_acceleration() const override;
    StructureEnergies    energies() const override;
    std::complex<double> tip_receptance(double frequency) const override;
    void                 node_deflections(Eigen::VectorXd& x, Eigen::VectorXd& w) const override;

    /**
     * @brief Restart from a given state at t = 0 with the energy ledger zeroed; the initial
     * acceleration solves M a = f(0) - K u - C v.
     * @param[in] displacement u(0) (units of the unknowns)
     * @param[in] velocity     u'(0) (units of the unknowns per second)
     */
    void set_state(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity);

    /** @brief The unknowns u at time(). */
    const Eigen::VectorXd& displacement() const { return u_; }
    /** @brief Their rates u' at time(). */
    const Eigen::VectorXd& velocity() const { return v_; }
    /** @brief The matrices and maps stepped. */
    const LinearSystem& system() const { return system_; }
    /** @brief Largest natural angular frequency of the system, omega_max [rad/s]. */
    double omega_max() const { return omega_max_; }
    /** @brief Steps taken since the initial state [-]. */
    unsigned long n_steps() const { return n_steps_; }

  private:
    void   check_step(double dt) const;
    void   factorise(double dt);
    double drive_value(double t) const;

    LinearSystem system_;
    double       omega_max_   = 0.0;
    double       stable_step_ = 0.0;

    Eigen::VectorXd u_, v_, a_;
    Eigen::VectorXd wrench_load_;      ///< A^T w for the wrench held now
    Eigen::VectorXd wrench_load_prev_; ///< A^T w contained in a_ (the load at time_)
    double          drive_prev_ = 0.0; ///< drive value contained in a_
    HarmonicDrive   drive_;

    double          factor_dt_ = 0.0;      ///< step the inverse below belongs to
    Eigen::MatrixXd step_inverse_;         ///< (M + dt/2 C)^{-1}
    Eigen::VectorXd v_old_, rhs_, v_mid_;  ///< work vectors, kept to avoid allocation per step

    double        time_    = 0.0;
    double        pending_dt_ = 0.0;      ///< step begun by drift() and not yet kicked; 0: none
    double        pending_time_ = 0.0;    ///< its end time
    double        time_carry_ = 0.0;      ///< rounding carried by the compensated time sum
    unsigned long n_steps_ = 0;
    StructureEnergies ledger_;             ///< the work and dissipation parts
  };
} // namespace pdamp::fem
