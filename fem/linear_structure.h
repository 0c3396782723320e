#pragma once
/**
 * @file linear_structure.h
 * @brief A LinearSystem (dense M, C, K: the lumped, Euler-Bernoulli and modal models) stepped
 * by the central-difference integrator (central_difference_structure.h). omega_max comes from
 * the generalised eigenproblem K phi = omega^2 M phi; (M + dt/2 C)^-1 is formed once per step
 * size, so that a step costs matrix-vector products only (O(n^2)).
 */
#include "fem/central_difference_structure.h"
#include "fem/linear_system.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  /** @brief A LinearSystem as a Structure (dense matrices; cost O(n^2) per step). */
  class LinearStructure : public CentralDifferenceStructure
  {
  public:
    /**
     * @brief Take the system and start at rest, unloaded, at t = 0.
     * @param[in] system matrices and maps; validated here (std::invalid_argument)
     */
    explicit LinearStructure(LinearSystem system);

    std::string          model() const override { return system_.model; }
    std::complex<double> tip_receptance(double frequency) const override;
    void                 node_deflections(Eigen::VectorXd& x, Eigen::VectorXd& w) const override;

    /** @brief The matrices and maps stepped. */
    const LinearSystem& system() const { return system_; }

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
    const Eigen::VectorXd& drive_vector() const override { return system_.drive; }
    void     wrench_load(const Vector6d& wrench, Eigen::VectorXd& load) const override;
    Vector6d attachment_of(const Eigen::VectorXd& q) const override;
    double   tip_component(const Eigen::VectorXd& q) const override;
    Eigen::Vector3d attachment_rest_world() const override { return system_.attachment_rest_world; }

    LinearSystem            system_;
    double                  factor_dt_ = 0.0; ///< step the inverse below belongs to
    Eigen::MatrixXd         step_inverse_;    ///< (M + dt/2 C)^{-1}
    mutable Eigen::VectorXd damping_force_;   ///< work vector of damping_power()
    /// At most small_size unknowns: the products of a step are formed coefficient by coefficient
    /// (lazyProduct) rather than by Eigen's general matrix-vector kernel, whose dispatch costs
    /// more than the arithmetic there: with the lumped model's 1 x 1 matrices the products were
    /// most of the structure's share of a coupled step (docs/benchmarks/README.md, "Where the time goes").
    static constexpr Eigen::Index small_size = 8;
    bool                          small_     = false;
    /// One unknown (the lumped model): the products as scalar arithmetic, the same bits.
    bool single_ = false;
  };
} // namespace pdamp::fem
