#pragma once
/**
 * @file euler_bernoulli_beam.h
 * @brief Euler-Bernoulli cantilever of Hermite cubic elements, clamped at x = 0, with a rigid tip
 * body (docs/design.md section 3). Unknowns: (w_i, theta_i) of nodes 1..N (node 0 is clamped), so
 * 2N unknowns; w [m] is the z deflection, theta = dw/dx [rad].
 *
 * Element matrices (the standard cubic Hermite element, e.g. Przemieniecki, Theory of Matrix
 * Structural Analysis, 1968; l element length, unknowns w1, theta1, w2, theta2):
 *   K_e = EI/l^3 [[12, 6l, -12, 6l], [6l, 4l^2, -6l, 2l^2], [-12, -6l, 12, -6l], [6l, 2l^2, -6l, 4l^2]]
 *   M_e = rho A l/420 [[156, 22l, 54, -13l], [22l, 4l^2, 13l, -3l^2], [54, 13l, 156, -22l],
 *                      [-13l, -3l^2, -22l, 4l^2]]
 * Lumped mass by HRZ (Hinton, Rock, Zienkiewicz 1976): keep the diagonal of M_e, scaled so
 * that the translational terms sum to the element mass: rho A l diag(1/2, l^2/78, 1/2, l^2/78).
 * Cubic Hermite elements give the exact static deflection at the nodes for nodal loads.
 */
#include "fem/linear_system.h"
#include "fem/parameters.h"
#include "fem/tip_body.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  /** @brief Assembled Euler-Bernoulli cantilever with its tip body. */
  class EulerBernoulliBeam
  {
  public:
    /**
     * @brief Assemble K and M (beam plus tip body on the tip node's unknowns).
     * @param[in] beam beam geometry and material; `elements` sets the mesh (uniform)
     * @param[in] tip  rigid body at the tip (zero mass: bare beam)
     * @param[in] mass_matrix consistent or HRZ-lumped beam mass (the tip body is exact either way)
     */
    EulerBernoulliBeam(const BeamParameters& beam, const TipBody& tip, MassMatrix mass_matrix);

    /** @brief Number of unknowns 2N [-]. */
    unsigned int n_unknowns() const { return 2 * n_elements_; }
    /** @brief Number of elements N [-]. */
    unsigned int n_elements() const { return n_elements_; }
    /** @brief Stiffness K [N/m, N, N m per unit w/theta]. */
    const Eigen::MatrixXd& stiffness() const { return stiffness_; }
    /** @brief Mass M [kg, kg m, kg m^2 per unit w/theta]. */
    const Eigen::MatrixXd& mass() const { return mass_; }
    /** @brief Flexural rigidity E b h^3 / 12 [N m^2]. */
    double flexural_rigidity() const { return flexural_rigidity_; }
    /** @brief Mass per length rho b h [kg/m]. */
    double mass_per_length() const { return mass_per_length_; }
    /** @brief The tip body. */
    const TipBody& tip_body() const { return tip_; }

    /** @brief Node coordinates x_0 = 0 .. x_N = L [m] (N + 1 entries, root included). */
    Eigen::VectorXd node_coordinates() const;

    /**
     * @brief Generalised load of a unit z force at x (Hermite shape functions at x).
     * @param[in] x position from the root, 0 < x <= L [m]
     */
    Eigen::VectorXd point_load(double x) const;

    /** @brief A (6 x 2N): cavity-centre displacement and rotation per unit unknown. */
    Eigen::Matrix<double, 6, Eigen::Dynamic> attachment_map() const;

    /** @brief Cavity centre at rest, (L - s, 0, e) [m]. */
    Eigen::Vector3d attachment_rest_world() const;

    /** @brief Unknowns of a rigid unit z translation: w_i = 1, theta_i = 0. */
    Eigen::VectorXd rigid_translation() const;

    /**
     * @brief Split a vector of unknowns into nodal deflections and slopes, root included.
     * @param[in]  q     2N unknowns (e.g. a mode shape)
     * @param[out] w     N + 1 deflections, w_0 = 0
     * @param[out] theta N + 1 slopes, theta_0 = 0
     */
    void nodal_values(const Eigen::VectorXd& q, Eigen::VectorXd& w, Eigen::VectorXd& theta) const;

  private:
    BeamParameters  beam_;
    TipBody         tip_;
    unsigned int    n_elements_;
    double          element_length_;
    double          flexural_rigidity_;
    double          mass_per_length_;
    Eigen::MatrixXd stiffness_;
    Eigen::MatrixXd mass_;
  };
} // namespace pdamp::fem
