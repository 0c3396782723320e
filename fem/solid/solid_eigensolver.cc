// SLEPc through deal.II (solid_eigensolver.h). The only translation unit that sees PETSc.
#include "fem/solid/solid_eigensolver.h"

#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/slepc_solver.h>
#include <deal.II/lac/slepc_spectral_transformation.h>
#include <deal.II/lac/solver_control.h>

#include <petscsys.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdamp::fem
{
  namespace
  {
    using dealii::PETScWrappers::SparseMatrix;
    using Vector = dealii::PETScWrappers::MPI::Vector;

    void require_petsc()
    {
      PetscBool initialised = PETSC_FALSE;
      PetscInitialized(&initialised);
      if (!initialised)
        throw std::logic_error("solid modal analysis: PETSc/SLEPc not initialised "
                               "(construct dealii::Utilities::MPI::MPI_InitFinalize first)");
    }

    // Copy a symmetric Eigen matrix (column-major: column j is row j) into a sequential AIJ.
    void to_petsc(const Eigen::SparseMatrix<double>& a, SparseMatrix& p)
    {
      const auto n = static_cast<unsigned int>(a.rows());
      std::vector<unsigned int> row_lengths(n);
      for (unsigned int j = 0; j < n; ++j)
        row_lengths[j] = static_cast<unsigned int>(a.outerIndexPtr()[j + 1] - a.outerIndexPtr()[j]);
      p.reinit(n, n, row_lengths, true);
      std::vector<unsigned int> cols;
      for (unsigned int j = 0; j < n; ++j)
      {
        const int begin = a.outerIndexPtr()[j], end = a.outerIndexPtr()[j + 1];
        cols.assign(a.innerIndexPtr() + begin, a.innerIndexPtr() + end);
        p.set(j, static_cast<unsigned int>(end - begin), cols.data(), a.valuePtr() + begin);
      }
      p.compress(dealii::VectorOperation::insert);
    }

    void set_option(const char* name, const char* value)
    {
      PetscOptionsSetValue(nullptr, name, value);
    }
  } // namespace

  SparseEigenpairs lowest_eigenpairs(const Eigen::SparseMatrix<double>& stiffness,
                                     const Eigen::SparseMatrix<double>& mass,
                                     const unsigned int                 n_modes)
  {
    require_petsc();
    const auto n = static_cast<unsigned int>(stiffness.rows());
    if (n_modes < 1 || n_modes >= n || mass.rows() != stiffness.rows())
      throw std::invalid_argument("solid modal analysis: 1 <= modes < unknowns needed");
    const auto start = std::chrono::steady_clock::now();

    SparseMatrix k, m;
    to_petsc(stiffness, k);
    to_petsc(mass, m);

    // Direct Cholesky factorisation of K - 0 M inside the spectral transformation, chosen by
    // options (solid_eigensolver.h). MUMPS where PETSc has it (faster than PETSc's own
    // factorisation on refinement 1; through options it does not crash as set_solver does),
    // else PETSc's own with nested-dissection ordering.
    set_option("-st_ksp_type", "preonly");
    set_option("-st_pc_type", "cholesky");
#ifdef DEAL_II_PETSC_WITH_MUMPS
    set_option("-st_pc_factor_mat_solver_type", "mumps");
#else
    set_option("-st_pc_factor_mat_ordering_type", "nd");
#endif

    // Relative residual 1e-12: the modes feed the modal reduction, whose tests compare
    // against the full model at 1e-8.
    dealii::SolverControl                     control(2000, 1e-12);
    dealii::SLEPcWrappers::SolverKrylovSchur  solver(control, MPI_COMM_SELF);
    dealii::SLEPcWrappers::TransformationShiftInvert shift_invert(
      MPI_COMM_SELF, dealii::SLEPcWrappers::TransformationShiftInvert::AdditionalData(0.0));
    solver.set_problem_type(EPS_GHEP);
    solver.set_which_eigenpairs(EPS_TARGET_MAGNITUDE);
    solver.set_target_eigenvalue(0.0);
    solver.set_transformation(shift_invert);

    std::vector<double> lambda(n_modes);
    std::vector<Vector> vectors(n_modes, Vector(MPI_COMM_SELF, n, n));
    try
    {
      solver.solve(k, m, lambda, vectors, n_modes);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(std::string("solid modal analysis: SLEPc failed: ") + e.what());
    }

    std::vector<unsigned int> order(n_modes);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](unsigned int a, unsigned int b) { return lambda[a] < lambda[b]; });
    SparseEigenpairs out;
    out.omega.resize(n_modes);
    out.shapes.resize(n, n_modes);
    for (unsigned int i = 0; i < n_modes; ++i)
    {
      const unsigned int j = order[i];
      if (!(lambda[j] > 0.0))
        throw std::runtime_error("solid modal analysis: non-positive eigenvalue (not clamped?)");
      out.omega[i] = std::sqrt(lambda[j]);
      Eigen::VectorXd phi(n);
      for (unsigned int r = 0; r < n; ++r)
        phi[r] = vectors[j][r];
      phi /= std::sqrt(phi.dot(mass * phi));
      out.shapes.col(i) = phi;
    }
    out.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

  double largest_eigenvalue(const Eigen::SparseMatrix<double>& stiffness,
                            const Eigen::SparseMatrix<double>& mass)
  {
    require_petsc();
    const auto   n = static_cast<unsigned int>(stiffness.rows());
    SparseMatrix k, m;
    to_petsc(stiffness, k);
    to_petsc(mass, m);
    // Shift (no inversion) transformation: the operator is M^-1 K, applied with a Cholesky
    // solve of M (nearly diagonal when lumped).
    set_option("-st_ksp_type", "preonly");
    set_option("-st_pc_type", "cholesky");
#ifdef DEAL_II_PETSC_WITH_MUMPS
    set_option("-st_pc_factor_mat_solver_type", "mumps");
#endif
    dealii::SolverControl                    control(5000, 1e-12);
    dealii::SLEPcWrappers::SolverKrylovSchur solver(control, MPI_COMM_SELF);
    dealii::SLEPcWrappers::TransformationShift shift(MPI_COMM_SELF);
    solver.set_problem_type(EPS_GHEP);
    solver.set_which_eigenpairs(EPS_LARGEST_MAGNITUDE);
    solver.set_transformation(shift);
    std::vector<double> lambda(1);
    std::vector<Vector> vectors(1, Vector(MPI_COMM_SELF, n, n));
    solver.solve(k, m, lambda, vectors, 1);
    return lambda[0];
  }
} // namespace pdamp::fem
