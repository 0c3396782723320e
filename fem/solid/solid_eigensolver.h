#pragma once
/**
 * @file solid_eigensolver.h
 * @brief The lowest modes of a large sparse generalised eigenproblem K phi = omega^2 M phi with
 * SLEPc via deal.II's wrappers (docs/design.md section 3): Krylov-Schur on the shift-and-invert
 * operator (K - sigma M)^-1 M with sigma = 0, the inverse applied by a sparse Cholesky
 * factorisation of K. The factorisation is chosen through PETSc options (-st_ksp_type preonly,
 * -st_pc_type cholesky, -st_pc_factor_mat_solver_type mumps where PETSc has MUMPS, else PETSc's
 * own Cholesky with nested-dissection ordering) and not through
 * TransformationShiftInvert::set_solver, which crashes with MUMPS in deal.II 9.4. The options
 * go into PETSc's global database; PETSC_OPTIONS can still add to them (e.g. -eps_view).
 *
 * PETSc and SLEPc must be initialised, e.g. by dealii::Utilities::MPI::MPI_InitFinalize.
 */
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace pdamp::fem
{
  /** @brief The lowest eigenpairs, ascending. */
  struct SparseEigenpairs
  {
    Eigen::VectorXd omega;  ///< natural angular frequencies [rad/s]
    Eigen::MatrixXd shapes; ///< n x k, mass-normalised (phi^T M phi = 1), sign as returned
    double          solve_seconds = 0.0; ///< wall time of the SLEPc solve [s]
  };

  /**
   * @brief The n_modes smallest eigenvalues of K phi = lambda M phi and their vectors.
   * @param[in] stiffness K, symmetric positive definite
   * @param[in] mass      M, symmetric positive definite
   * @param[in] n_modes   k, 1..n [-]
   * @throws std::logic_error when PETSc is not initialised; std::runtime_error when SLEPc does
   * not converge
   */
  SparseEigenpairs lowest_eigenpairs(const Eigen::SparseMatrix<double>& stiffness,
                                     const Eigen::SparseMatrix<double>& mass,
                                     unsigned int                       n_modes);

  /**
   * @brief The largest eigenvalue lambda_max of K phi = lambda M phi by SLEPc (Krylov-Schur, no
   * transformation), to check the power iteration of the explicit model [1/s^2].
   * @param[in] stiffness K
   * @param[in] mass      M
   */
  double largest_eigenvalue(const Eigen::SparseMatrix<double>& stiffness,
                            const Eigen::SparseMatrix<double>& mass);
} // namespace pdamp::fem
