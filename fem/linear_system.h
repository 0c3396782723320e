#pragma once
/**
 * @file linear_system.h
 * @brief The matrices of a linear structure M q'' + C q' + K q = b F(t) + A^T w (docs/design.md
 * section 3), the form all Eigen-based models reduce to: the lumped model (one unknown), the
 * Euler-Bernoulli beam (nodal deflections and slopes) and modal reductions (modal coordinates).
 */
#include <Eigen/Core>

#include <string>

namespace pdamp::fem
{
  /**
   * @brief Dense matrices and load/output maps of one model with n unknowns q.
   *
   * Units depend on the unknowns (m and rad for the beam, sqrt(kg) m for mass-normalised modal
   * coordinates); the products below are always SI: q^T M q [kg m^2], b . q [m], A q [m, rad].
   */
  struct LinearSystem
  {
    std::string     model;     ///< `structure/model` keyword
    Eigen::MatrixXd mass;      ///< M, symmetric positive definite
    Eigen::MatrixXd damping;   ///< C, symmetric positive semi-definite
    Eigen::MatrixXd stiffness; ///< K, symmetric positive definite (the structure is supported)
    /** @brief b: generalised load of a unit tip-equivalent drive force (structure.h). */
    Eigen::VectorXd drive;
    /**
     * @brief A (6 x n): displacement (rows 0-2) and small rotation (rows 3-5) of the cavity's
     * inside centre per unit q; its transpose maps a wrench (force; moment) to generalised loads
     * by virtual work.
     */
    Eigen::Matrix<double, 6, Eigen::Dynamic> attachment;
    /** @brief r: the q that a unit rigid z translation of the support gives (effective masses). */
    Eigen::VectorXd base_influence;
    Eigen::Vector3d attachment_rest_world = Eigen::Vector3d::Zero(); ///< inside centre at rest [m]
    /**
     * @brief Optional, for pictures of the deformed beam (apps' XDMF): x of the beam's nodes,
     * root included [m], and the map D (nodes x n) from q to their z deflections, w = D q [m].
     * Empty for a model without beam nodes.
     */
    Eigen::VectorXd node_x;
    Eigen::MatrixXd node_deflection; ///< D, node_x.size() x n, or empty

    /** @brief Number of unknowns n [-]. */
    unsigned int n_unknowns() const { return static_cast<unsigned int>(mass.rows()); }

    /** @brief Check dimensions and finiteness; throws std::invalid_argument. */
    void validate() const;
  };
} // namespace pdamp::fem
