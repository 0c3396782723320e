#pragma once
/**
 * @file structure.h
 * @brief The one interface every structure model implements (docs/design.md section 3): the lumped
 * mass-spring, the Euler-Bernoulli beam, modal reductions and, later, the deal.II solid. The
 * coupling talks to a structure only through this class and the two boundary structs of
 * core/cavity_boundary.h; one virtual call per step, nothing per unknown.
 *
 * Conventions shared by all models:
 * - world frame: origin at the beam root on the neutral axis, x along the beam, z up (the
 *   vibration direction);
 * - the attachment point is the cavity's inside centre; "tip" displacement means the z
 *   displacement of that point (the lumped model's mass, the paper's "master cavity node");
 * - the drive is a harmonic force F sin(theta(t)), theta = theta_s + 2 pi f (t - t_s): the phase
 *   theta runs on continuously where set_drive() changes the frequency at t_s (a stepped-sine
 *   sweep has no phase jump), and theta = 2 pi f t from a set_state() at t = 0; F is the
 *   tip-equivalent amplitude: the lumped model applies it at the mass, continuum models apply
 *   F phi_c1 / phi_s1 at the stinger so that every model sees the same first-mode modal force
 *   (docs/design.md section 1; phi_c1, phi_s1: mode-1 displacement at cavity and stinger).
 */
#include "core/cavity_boundary.h"
#include "core/state_archive.h"

#include <Eigen/Core>

#include <complex>
#include <stdexcept>
#include <string>

namespace pdamp::fem
{
  /** @brief The harmonic drive F sin(2 pi f t). */
  struct HarmonicDrive
  {
    double amplitude = 0.0; ///< tip-equivalent force amplitude F [N]
    double frequency = 0.0; ///< f [Hz]
  };

  /**
   * @brief Energy ledger of a structure since its initial state [J].
   *
   * Work and dissipation are accumulated with the step-midpoint velocity, dt f_mid . v_mid and
   * dt v_mid^T C v_mid, which makes the residual of a central-difference run exactly
   * (dt^2/4) sum u_mid^T K (a_{n+1} - a_n): bounded and O(dt^2).
   */
  struct StructureEnergies
  {
    double kinetic        = 0.0; ///< 1/2 v^T M v [J]
    double strain         = 0.0; ///< 1/2 u^T K u [J]
    double dissipated     = 0.0; ///< work absorbed by structural damping [J]
    double drive_work     = 0.0; ///< work done by the harmonic drive [J]
    double wrench_work    = 0.0; ///< work done by the applied cavity wrench (the particles) [J]
    double initial_stored = 0.0; ///< kinetic + strain energy of the initial state [J]

    /** @brief Input minus stored minus dissipated [J]; zero for an exact integrator. */
    double residual() const
    {
      return drive_work + wrench_work + initial_stored - kinetic - strain - dissipated;
    }
  };

  /**
   * @brief Steady response of the cavity's inside centre to harmonic loads at one frequency:
   * translation x, y, z [m] then rotation about x, y, z [rad] (rows), as complex amplitudes with
   * motion Im(X e^{i 2 pi f t}) under a load Im(e^{i 2 pi f t}).
   */
  struct AttachmentReceptance
  {
    /// Per unit tip-equivalent drive force [m/N, rad/N]; row 2 is tip_receptance().
    Eigen::Matrix<std::complex<double>, 6, 1> drive;
    /// Per unit wrench at the inside centre, force x, y, z [N] then moment x, y, z [N m]
    /// (columns): the cavity's own receptance matrix [m/N, m/(N m), rad/N, rad/(N m)].
    Eigen::Matrix<std::complex<double>, 6, 6> wrench;
  };

  /** @brief A linear structure carrying the cavity, stepped explicitly. */
  class Structure
  {
  public:
    virtual ~Structure() = default;

    /** @brief Model keyword as in `structure/model` (`lumped`, `eb`, `eb-modal`, ...). */
    virtual std::string model() const = 0;

    /** @brief Number of unknowns (physical DoFs or modal coordinates) [-]. */
    virtual unsigned int n_unknowns() const = 0;

    /** @brief Largest step the explicit scheme accepts, 2 / omega_max [s]. */
    virtual double stable_step() const = 0;

    /** @brief Current time [s], 0 at the initial state. */
    virtual double time() const = 0;

    /**
     * @brief Advance one central-difference step from t to t + dt. The drive is evaluated at
     * t + dt and the wrench last passed to apply_wrench() is taken as the load at t + dt.
     * @param[in] dt step [s]; must be positive and not above stable_step()
     * @throws std::invalid_argument naming `time/dt` and the value, before any state changes
     */
    virtual void step(double dt) = 0;

    /**
     * @brief First part of step() in a coupled run (velocity Verlet, docs/design.md section 4):
     * half kick and drift to t + dt, so that attachment_motion() gives the cavity at t + dt
     * (velocity predicted as v_n + dt a_n) before the particles' load there is known. Then
     * apply_wrench() with that load and kick() finish the step: one force evaluation per step,
     * and the coupling force is not lagged by a step (which would make the coupled energy
     * residual first order in dt). The default runs the whole step with the held wrench, for a
     * model that cannot split; kick() is then a no-op.
     * @param[in] dt step [s], as for step()
     */
    virtual void drift(double dt) { step(dt); }

    /** @brief Second part of the step begun by drift(): second half kick with the held wrench. */
    virtual void kick() {}

    /** @brief Rigid-body motion of the cavity's inside centre at time(). */
    virtual CavityMotion attachment_motion() const = 0;

    /**
     * @brief Position and rotation of attachment_motion() alone, velocities left zero: what a
     * coupled step with one DEM step per structure step needs (it forms the walls' velocities
     * from the positions), without the cost of the velocities.
     */
    virtual CavityMotion attachment_pose() const
    {
      CavityMotion m           = attachment_motion();
      m.velocity_world         = Eigen::Vector3d::Zero();
      m.angular_velocity_world = Eigen::Vector3d::Zero();
      return m;
    }

    /**
     * @brief Set the load the particles exert on the cavity; it stays until replaced.
     * @param[in] wrench force [N] and moment about the inside centre [N m], world frame
     */
    virtual void apply_wrench(const CavityWrench& wrench) = 0;

    /** @brief Set the harmonic drive; it takes effect from the next step on, its phase
     * continuing from drive_phase() now. */
    virtual void set_drive(const HarmonicDrive& drive) = 0;

    /**
     * @brief Restart at t = 0 (energy ledger zeroed, drive phase 0) about the static equilibrium
     * under the wrench held now, K u_s = A^T w (docs/design.md section 5): at rest there, or,
     * with `harmonic`, in the steady motion of the linear model under the drive set now with a
     * rigid mass carried at the cavity's inside centre (translation only: a fill riding along),
     * u(t) = u_s + Im(U e^{i Omega t}), (K + i Omega C - Omega^2 (M + m A_t^T A_t)) U = b F.
     * @param[in] harmonic     add the steady harmonic motion (needs a drive of positive frequency)
     * @param[in] carried_mass m [kg], not negative
     */
    virtual void start_from_equilibrium(bool harmonic, double carried_mass) = 0;

    /** @brief Phase theta of the drive F sin(theta) at time() [rad] (not wrapped). */
    virtual double drive_phase() const = 0;

    /** @brief z displacement of the cavity's inside centre at time() [m]. */
    virtual double tip_displacement() const = 0;

    /** @brief z acceleration of the cavity's inside centre at time() [m/s^2] (the paper's
     * accelerometer signal, docs/design.md section 5). */
    virtual double tip_acceleration() const = 0;

    /** @brief The energy ledger at time(). */
    virtual StructureEnergies energies() const = 0;

    /**
     * @brief Analytic steady-state tip response to the drive at frequency f: the complex H with
     * tip displacement |H| F sin(2 pi f t + arg H) under F sin(2 pi f t).
     * @param[in] frequency f [Hz]
     * @return H [m/N]
     */
    virtual std::complex<double> tip_receptance(double frequency) const = 0;

    /**
     * @brief The cavity's steady response at frequency f to the drive and to a wrench at its
     * inside centre (the load a fill puts on it), of the model as stepped.
     * @param[in] frequency f [Hz]
     * @throws std::invalid_argument for a model without it (the default), or where f is an
     *         undamped natural frequency
     */
    virtual AttachmentReceptance attachment_receptance(double frequency) const
    {
      (void)frequency;
      throw std::invalid_argument("structure/model = " + model() + " gives no attachment receptance");
    }

    /**
     * @brief For pictures only (the run's XDMF): the beam's nodes at time(), x along the beam
     * at rest [m] and z deflection [m] (axial motion neglected, as in the EB model). The lumped
     * model gives its first-mode shape times its coordinate; the default, for a model without
     * beam nodes, leaves both empty.
     * @param[out] x node positions along the beam, root included [m]
     * @param[out] w their z deflections [m]
     */
    virtual void node_deflections(Eigen::VectorXd& x, Eigen::VectorXd& w) const
    {
      x.resize(0);
      w.resize(0);
    }

    /**
     * @brief Save or restore the state (unknowns, their rates, loads, drive, time, ledger) for
     * checkpoint and restart (core/state_archive.h): a structure built from the same case and
     * restored steps on exactly as the one saved. Operators are the case's, not state.
     * @throws std::invalid_argument for a model that cannot (the default)
     */
    virtual void checkpoint(StateArchive& a)
    {
      (void)a;
      throw std::invalid_argument("--checkpoint-every: structure/model = " + model() + " cannot be checkpointed");
    }
  };
} // namespace pdamp::fem
