// GoogleTest main for the solid tests: PETSc and SLEPc need MPI initialised before the first
// modal solve and finalised after the last, once per process.
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
