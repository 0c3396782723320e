#pragma once
/**
 * @file mpi_session.h
 * @brief MPI (and with it PETSc and SLEPc) is started only by the subcommands that need it (the
 * solid model, parallel sweeps): starting it costs ~0.45 s, more than most small runs take.
 */
namespace pdamp
{
  /** @brief Keep main()'s arguments for a later MPI start (call first thing in main). */
  void remember_arguments_for_mpi(int argc, char** argv);

  /**
   * @brief Start MPI, PETSc and SLEPc once, one thread per rank; they are finalised at program
   * exit. Safe to call repeatedly.
   */
  void require_mpi();

  /** @brief This process's rank and the number of ranks (0 and 1 before require_mpi()). */
  unsigned int mpi_rank();
  unsigned int mpi_size();

  /** @brief True when mpirun (OpenMPI, MPICH or PMIx) started this process as one of several ranks. */
  bool launched_as_several_ranks();
} // namespace pdamp
