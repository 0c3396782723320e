#pragma once
/**
 * @file modal_data.h
 * @brief What a modal reduction needs from any model (EB beam now, the deal.II solid later):
 * for each of K mass-normalised modes its frequency, damping, drive force and the cavity's
 * motion. Any model that can fill this struct gets a modal reduction (modal_reduction.h).
 */
#include "fem/linear_system.h"

#include <Eigen/Core>

#include <string>

namespace pdamp::fem
{
  /** @brief K mass-normalised modes (phi^T M phi = 1), ascending in frequency. */
  struct ModalData
  {
    std::string     model;         ///< model the modes came from (`eb`, `solid`, ...)
    Eigen::VectorXd omega;         ///< natural angular frequencies [rad/s]
    Eigen::VectorXd damping_ratio; ///< modal damping ratios [-]
    /** @brief Per mode: cavity inside-centre displacement (rows 0-2) [m] and rotation (rows 3-5)
     * [rad] per unit modal coordinate (the modal coordinate is in sqrt(kg) m). */
    Eigen::Matrix<double, 6, Eigen::Dynamic> attachment;
    /** @brief Per mode: modal force of a unit tip-equivalent drive force, phi^T b [1/sqrt(kg)];
     * entry 0 equals attachment(2, 0) (same first-mode force as the lumped model). */
    Eigen::VectorXd drive;
    /** @brief Per mode: participation Gamma = phi^T M r for a rigid z translation r [sqrt(kg)]. */
    Eigen::VectorXd participation;
    Eigen::Vector3d attachment_rest_world = Eigen::Vector3d::Zero(); ///< inside centre at rest [m]

    /** @brief K [-]. */
    unsigned int n_modes() const { return static_cast<unsigned int>(omega.size()); }
    /** @brief f_i = omega_i / (2 pi) [Hz]. */
    Eigen::VectorXd frequencies_hz() const;
    /** @brief Modal masses for the shape scaled to unit tip (cavity z) displacement,
     * 1 / attachment(2, i)^2 [kg]; mode 1's is the lumped model's mass. */
    Eigen::VectorXd modal_masses() const;
    /** @brief Effective masses for support motion along z, Gamma_i^2 [kg]. */
    Eigen::VectorXd effective_masses() const;
    /** @brief The first k modes (k <= n_modes(), else std::invalid_argument). */
    ModalData first(unsigned int k) const;
    /** @brief Sizes, positive ascending frequencies, ratios in [0, 1); std::invalid_argument. */
    void validate() const;
  };

  /** @brief All eigenpairs of K phi = omega^2 M phi, shapes mass-normalised (columns). */
  struct Eigenmodes
  {
    Eigen::VectorXd omega;  ///< ascending [rad/s]
    Eigen::MatrixXd shapes; ///< n x n, phi^T M phi = I
  };

  /**
   * @brief Solve the generalised eigenproblem with Eigen's GeneralizedSelfAdjointEigenSolver.
   * Each shape's sign is fixed so that its cavity z displacement (attachment row 2) is
   * positive, or, where that vanishes, its largest entry.
   * @param[in] stiffness  K, symmetric positive definite
   * @param[in] mass       M, symmetric positive definite
   * @param[in] attachment A (6 x n), only used for the sign convention
   */
  Eigenmodes solve_eigenmodes(const Eigen::MatrixXd&                          stiffness,
                              const Eigen::MatrixXd&                          mass,
                              const Eigen::Matrix<double, 6, Eigen::Dynamic>& attachment);

  /**
   * @brief Modal damping matrix C = M Phi diag(2 zeta_i omega_i) Phi^T M over all modes, so that
   * mode i has damping ratio zeta_i exactly and the modes stay uncoupled.
   * @param[in] mass  M
   * @param[in] modes all eigenpairs
   * @param[in] zeta  one ratio per mode [-]
   */
  Eigen::MatrixXd modal_damping_matrix(const Eigen::MatrixXd& mass,
                                       const Eigenmodes&      modes,
                                       const Eigen::VectorXd& zeta);

  /**
   * @brief The first k modes of a system with their damping ratios, projections of drive,
   * attachment and support motion.
   * @param[in] system the model's matrices
   * @param[in] modes  its eigenpairs (solve_eigenmodes(system.stiffness, system.mass, ...))
   * @param[in] zeta   damping ratio of each of the first k modes [-]
   * @param[in] k      modes kept, 1..n
   */
  ModalData project_modes(const LinearSystem& system,
                          const Eigenmodes&   modes,
                          const Eigen::VectorXd& zeta,
                          unsigned int        k);
} // namespace pdamp::fem
