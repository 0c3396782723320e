#include "apps/session/mpi_session.h"

#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace pdamp
{
  namespace
  {
    int    saved_argc = 0;
    char** saved_argv = nullptr;
    std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize> session; // finalised at exit
  } // namespace

  void remember_arguments_for_mpi(const int argc, char** argv)
  {
    saved_argc = argc;
    saved_argv = argv;
  }

  void require_mpi()
  {
    if (!session)
      session = std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(saved_argc, saved_argv, 1);
  }

  unsigned int mpi_rank() { return session ? dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) : 0; }

  unsigned int mpi_size() { return session ? dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) : 1; }

  bool launched_as_several_ranks()
  {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
      if (const char* v = std::getenv(name); v != nullptr && std::atoi(v) > 1)
        return true;
    return false;
  }
} // namespace pdamp
