#pragma once
/**
 * @file solid_explicit_structure.h
 * @brief The full solid model (`structure/model = solid`) stepped by the central-difference
 * integrator (central_difference_structure.h) with the lumped (Gauss-Lobatto) mass and sparse
 * matrices: a step costs one sparse K product.
 *
 * Mass: diagonal on the nodal unknowns and a 6 x 6 block on the cavity body's (the tied
 * footprint nodes' lumped masses condense onto the body off its centre), inverted once.
 *
 * Stable step 2 / omega_max with omega_max^2 the largest eigenvalue of M^-1 K, by power
 * iteration with the Rayleigh quotient rho (until it changes by less than 1e-9 relative per
 * iteration), plus the residual bound eta and a margin of 1e-3 for the clustered top of the
 * mesh spectrum: (rho + eta)(1 + 1e-3) (power_iteration_lambda_max(); the test checks it
 * against SLEPc's lambda_max: never below, at most 2e-3 above, so the stable step is at most
 * 0.1 % conservative). Damping ratio 0 does not change the
 * limit (gamma = 1/2, Hughes sec. 9.1.2).
 *
 * Damping: the modal ratio zeta on the lowest computed modes Phi_d (mass-normalised with the
 * lumped mass), C = M Phi_d diag(2 zeta omega) Phi_d^T M, as the EB model's modal damping
 * restricted to the modes that were computed; the higher mesh modes are undamped (nothing near
 * their frequency drives them: the drive is near mode 1 and the particles' impulses are spread
 * over milliseconds). Being of low rank, C keeps the step explicit: by the Woodbury identity
 * (M + dt/2 C)^-1 = M^-1 - Phi_d diag(g) Phi_d^T, g_i = d_i / (1 + d_i), d_i = dt zeta omega_i.
 */
#include "fem/central_difference_structure.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>

namespace pdamp::fem
{
  /** @brief What the explicit solid needs, in reduced unknowns (solid_discretization.h). */
  struct SolidExplicitSetup
  {
    std::string                 model = "solid"; ///< model keyword
    Eigen::SparseMatrix<double> stiffness;       ///< K, SPD
    /** @brief Lumped M: diagonal except the 6 x 6 block at body_index. */
    Eigen::SparseMatrix<double> lumped_mass;
    unsigned int                body_index = 0;  ///< first of the six cavity-body unknowns
    Eigen::VectorXd             drive;           ///< b per unit tip-equivalent force
    Eigen::MatrixXd             damped_shapes;   ///< Phi_d (n x k), phi^T M phi = 1
    Eigen::VectorXd             damped_omega;    ///< their omega [rad/s]
    Eigen::VectorXd             damping_ratio;   ///< their zeta [-]
    Eigen::Vector3d             rest_world = Eigen::Vector3d::Zero(); ///< cavity centre [m]
  };

  /**
   * @brief Largest eigenvalue of M^-1 K by power iteration (deterministic start vector), on
   * the safe side: (rho + eta)(1 + power_iteration_margin).
   * @param[in]  stiffness  K
   * @param[in]  apply_mass_inverse callable r -> M^-1 r
   * @param[in]  mass       M (for the Rayleigh quotient)
   * @param[out] iterations iterations used [-]
   * @return lambda_max [1/s^2]
   */
  /** @brief Relative margin added to the power-iteration lambda_max [-]
   * (power_iteration_lambda_max()). */
  inline constexpr double power_iteration_margin = 1e-3;

  template <typename MassInverse>
  double power_iteration_lambda_max(const Eigen::SparseMatrix<double>& stiffness,
                                    const MassInverse&                 apply_mass_inverse,
                                    const Eigen::SparseMatrix<double>& mass,
                                    unsigned int&                      iterations);

  /** @brief The explicit full solid as a Structure. */
  class SolidExplicitStructure : public CentralDifferenceStructure
  {
  public:
    /** @param[in] setup matrices and maps; checked here (std::invalid_argument) */
    explicit SolidExplicitStructure(SolidExplicitSetup setup);

    std::string          model() const override { return s_.model; }
    /** @brief Direct sparse solve of (K - Omega^2 M + i Omega C) U = b (Woodbury for C). */
    std::complex<double> tip_receptance(double frequency) const override;

    /** @brief Power iterations used for omega_max [-]. */
    unsigned int power_iterations() const { return power_iterations_; }
    /** @brief M^-1 r with the lumped mass. */
    Eigen::VectorXd apply_mass_inverse(const Eigen::VectorXd& r) const;
    /** @brief The matrices stepped. */
    const SolidExplicitSetup& setup() const { return s_; }

  private:
    void   subtract_internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                   Eigen::VectorXd& r) const override;
    void   solve_mass(const Eigen::VectorXd& r, Eigen::VectorXd& a) const override;
    void   solve_step_mass(double dt, const Eigen::VectorXd& r, Eigen::VectorXd& a) override;
    double damping_power(const Eigen::VectorXd& v) const override;
    Eigen::VectorXcd solve_dynamic_stiffness(double omega, double carried_mass,
                                             const Eigen::VectorXd& load) const override;
    double kinetic_energy(const Eigen::VectorXd& v) const override;
    double strain_energy(const Eigen::VectorXd& u) const override;
    const Eigen::VectorXd& drive_vector() const override { return s_.drive; }
    void     wrench_load(const Vector6d& wrench, Eigen::VectorXd& load) const override;
    // The six body unknowns are the attachment itself.
    Vector6d attachment_of(const Eigen::VectorXd& q) const override { return q.tail<6>(); }
    double   tip_component(const Eigen::VectorXd& q) const override { return q[s_.body_index + 2]; }
    Eigen::Vector3d attachment_rest_world() const override { return s_.rest_world; }
    double          wrench_load_power(const Eigen::VectorXd& load, const Eigen::VectorXd& v) const override
    {
      return Vector6d(load.tail<6>()).dot(v.tail<6>());
    }
    // C v
    Eigen::VectorXd damping_times(const Eigen::VectorXd& v) const;

    SolidExplicitSetup          s_;
    Eigen::VectorXd             inverse_diagonal_;  ///< 1/M_ii off the body block
    Eigen::Matrix<double, 6, 6> body_inverse_;      ///< inverse of the body block
    Eigen::MatrixXd             mass_shapes_;       ///< M Phi_d
    Eigen::VectorXd             modal_damping_;     ///< 2 zeta omega per damped mode [1/s]
    unsigned int                power_iterations_ = 0;
  };

  template <typename MassInverse>
  double power_iteration_lambda_max(const Eigen::SparseMatrix<double>& stiffness,
                                    const MassInverse&                 apply_mass_inverse,
                                    const Eigen::SparseMatrix<double>& mass,
                                    unsigned int&                      iterations)
  {
    const Eigen::Index n = stiffness.rows();
    // A start vector with a component along every mode: alternating signs excite the
    // highest (checkerboard) mesh modes strongly, the slow ramp keeps the others non-zero.
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i)
      x[i] = ((i % 2 == 0) ? 1.0 : -1.0) * (1.0 + 0.5 * std::sin(0.37 * static_cast<double>(i)));
    x /= std::sqrt(x.dot(mass * x));
    double rho = 0.0;
    for (iterations = 1; iterations <= 100000; ++iterations)
    {
      const Eigen::VectorXd kx      = stiffness * x;
      const double          rho_new = x.dot(kx); // x is M-normalised
      x = apply_mass_inverse(kx);
      x /= std::sqrt(x.dot(mass * x));
      const bool converged = std::abs(rho_new - rho) <= 1e-9 * rho_new;
      rho                  = rho_new;
      if (converged)
        break;
    }
    // The Rayleigh quotient approaches lambda_max from below. Some eigenvalue lies within the
    // residual norm eta = |K x - rho M x|_{M^-1} of rho (Krylov-Bogoliubov): rho + eta bounds
    // the eigenvalue the iteration has settled on. The mesh's many alike elements cluster the
    // top eigenvalues, within which the iteration moves only slowly; the margin covers that
    // cluster's width (measured 1.6e-4 on the base mesh, below 1e-5 on refinement 1).
    const Eigen::VectorXd kx = stiffness * x;
    const double          q  = x.dot(kx);
    const Eigen::VectorXd r  = kx - q * (mass * x);
    const double          eta = std::sqrt(std::max(0.0, r.dot(apply_mass_inverse(r))));
    return (q + eta) * (1.0 + power_iteration_margin);
  }
} // namespace pdamp::fem
