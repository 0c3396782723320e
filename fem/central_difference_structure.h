#pragma once
/**
 * @file central_difference_structure.h
 * @brief The one explicit integrator of the structure models: central difference, written as
 * velocity Verlet (Newmark beta = 0, gamma = 1/2; Hughes, The Finite Element Method, sec. 9.1.3):
 *   v* = v_n + dt/2 a_n,  u_{n+1} = u_n + dt v*,
 *   (M + dt/2 C) a_{n+1} = f_{n+1} - K u_{n+1} - C v*,  v_{n+1} = v* + dt/2 a_{n+1},
 * i.e. the classical central difference with the damping term C (u_{n+1} - u_{n-1}) / (2 dt).
 * It is second order, and for gamma = 1/2 its stability limit omega_max dt <= 2 does not depend
 * on the damping (Hughes sec. 9.1.2: Omega_crit = 1/sqrt(gamma/2 - beta) when gamma = 1/2), so
 * stable_step() = 2 / omega_max. At omega_max dt = 2 the highest mode grows linearly, so a step
 * is accepted only up to 2 / omega_max and refused above.
 *
 * This class owns what every model shares: the state u, v, a, the drift/kick split of a coupled
 * step, the compensated time sum, the drive, the held cavity load, the energy ledger
 * (structure.h) and the step check. A model derives from it and supplies its operators: K and C
 * applied to vectors, M^-1 and (M + dt/2 C)^-1, the drive vector, the attachment map A (cavity
 * motion = A q) and its transpose for loads. The dense LinearStructure (lumped, Euler-Bernoulli,
 * modal) and the sparse SolidExplicitStructure are the two.
 */
#include "fem/stability_probe.h"
#include "fem/structure.h"

#include <Eigen/Core>

#include <limits>
#include <string>

namespace pdamp::fem
{
  /** @brief Six components of a rigid-body quantity: translation x, y, z, then rotation. */
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  /** @brief Central-difference stepping of M u'' + C u' + K u = b F sin(2 pi f t) + A^T w. */
  class CentralDifferenceStructure : public Structure
  {
  public:
    unsigned int      n_unknowns() const override { return static_cast<unsigned int>(u_.size()); }
    double            stable_step() const override { return 2.0 / omega_max_; }
    double            time() const override { return time_; }
    void              step(double dt) override;
    void              drift(double dt) override;
    void              kick() override;
    CavityMotion      attachment_motion() const override;
    CavityMotion      attachment_pose() const override;
    void              apply_wrench(const CavityWrench& wrench) override;
    void              set_drive(const HarmonicDrive& drive) override;
    double            drive_phase() const override { return phase_at(time_); }
    void              start_from_equilibrium(bool harmonic, double carried_mass) override;
    double            tip_displacement() const override { return tip_component(u_); }
    double            tip_acceleration() const override { return tip_component(a_); }
    StructureEnergies energies() const override;
    /** @brief Seven solves of the dynamic stiffness (solve_dynamic_stiffness), drive and wrench. */
    AttachmentReceptance attachment_receptance(double frequency) const override;
    void              checkpoint(StateArchive& a) override;

    /**
     * @brief Restart from a given state at t = 0 with the energy ledger zeroed and the drive's
     * phase 0; the initial acceleration solves M a = f(0) + A^T w - K u - C v (the full
     * damping, not the step's; w the wrench held now).
     * @param[in] displacement u(0) (units of the unknowns)
     * @param[in] velocity     u'(0) (units of the unknowns per second)
     */
    void set_state(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity);

    /** @brief The unknowns u at time(). */
    const Eigen::VectorXd& displacement() const { return u_; }
    /** @brief Their rates u' at time(). */
    const Eigen::VectorXd& velocity() const { return v_; }
    /** @brief Largest natural angular frequency of the model, omega_max [rad/s]. */
    double omega_max() const { return omega_max_; }
    /** @brief Steps taken since the initial state [-]. */
    unsigned long n_steps() const { return n_steps_; }

  protected:
    /**
     * @brief Called by a model's constructor once its operators work: sizes the state, takes
     * omega_max and starts at rest, unloaded, at t = 0.
     * @param[in] n_unknowns size of u [-]
     * @param[in] omega_max  largest natural angular frequency [rad/s], > 0
     * @param[in] omega_max_basis how omega_max was found, for the refusal of a step (e.g.
     *            "by power iteration"; empty: the generalised eigenproblem)
     */
    void start(Eigen::Index n_unknowns, double omega_max, std::string omega_max_basis);

    /** @brief r -= K u, then r -= C v. */
    virtual void subtract_internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                         Eigen::VectorXd& r) const = 0;
    /** @brief a = M^-1 r. */
    virtual void solve_mass(const Eigen::VectorXd& r, Eigen::VectorXd& a) const = 0;
    /** @brief a = (M + dt/2 C)^-1 r (a model may factorise once per step size). */
    virtual void solve_step_mass(double dt, const Eigen::VectorXd& r, Eigen::VectorXd& a) = 0;
    /** @brief v^T C v [W per unit velocity squared: the damping's power at velocity v]. */
    virtual double damping_power(const Eigen::VectorXd& v) const = 0;
    /** @brief 1/2 v^T M v [J]. */
    virtual double kinetic_energy(const Eigen::VectorXd& v) const = 0;
    /** @brief 1/2 u^T K u [J]. */
    virtual double strain_energy(const Eigen::VectorXd& u) const = 0;
    /** @brief b: the generalised load of a unit tip-equivalent drive force. */
    virtual const Eigen::VectorXd& drive_vector() const = 0;
    /** @brief load = A^T w, the generalised load of a cavity wrench (virtual work). */
    virtual void wrench_load(const Vector6d& wrench, Eigen::VectorXd& load) const = 0;
    /** @brief A q: the cavity's translation and rotation (or their rates) for unknowns q. */
    virtual Vector6d attachment_of(const Eigen::VectorXd& q) const = 0;
    /** @brief The z row of A q: the tip (cavity centre) z component. */
    virtual double tip_component(const Eigen::VectorXd& q) const = 0;
    /** @brief Position of the cavity's inside centre at rest [m]. */
    virtual Eigen::Vector3d attachment_rest_world() const = 0;
    /**
     * @brief U with (K + i Omega C - Omega^2 (M + m A_t^T A_t)) U = load, A_t the translation
     * rows of A (a rigid mass m carried at the cavity centre); Omega = 0 gives K U = load.
     * @throws std::invalid_argument naming `drive/frequency` where the matrix is singular
     */
    virtual Eigen::VectorXcd solve_dynamic_stiffness(double omega, double carried_mass,
                                                     const Eigen::VectorXd& load) const = 0;
    /** @brief load . v, the power of a generalised wrench load at velocity v; a model whose
     *  wrench loads live on a few unknowns sums over those only. */
    virtual double wrench_load_power(const Eigen::VectorXd& load, const Eigen::VectorXd& v) const
    {
      return load.dot(v);
    }

  private:
    /// The probe steps beyond stable_step() on purpose (fem/stability_probe.h).
    friend StableStepMeasurement measure_stable_step(CentralDifferenceStructure&, unsigned int, double, double);
    void   check_step(double dt) const;
    double drive_value(double t) const;
    double phase_at(double t) const;

    double      omega_max_ = 0.0;
    std::string omega_max_basis_;

    Eigen::VectorXd u_, v_, a_;
    Eigen::VectorXd wrench_load_;      ///< A^T w for the wrench held now
    Eigen::VectorXd wrench_load_prev_; ///< A^T w contained in a_ (the load at time_)
    double          drive_prev_ = 0.0; ///< drive value contained in a_
    HarmonicDrive   drive_;
    double          phase_switch_ = 0.0; ///< drive phase at the last change of drive [rad]
    double          time_switch_  = 0.0; ///< time of that change [s]
    Eigen::VectorXd v_old_, rhs_, v_mid_, load_sum_; ///< work vectors (no allocation per step)

    double            time_         = 0.0;
    double            pending_dt_   = 0.0; ///< step begun by drift() and not yet kicked; 0: none
    double            checked_dt_   = std::numeric_limits<double>::quiet_NaN(); ///< the last step size check_step() passed (NaN: none)
    double            pending_time_ = 0.0; ///< its end time
    double            time_carry_   = 0.0; ///< rounding carried by the compensated time sum
    unsigned long     n_steps_      = 0;
    StructureEnergies ledger_;             ///< the work and dissipation parts
  };
} // namespace pdamp::fem
