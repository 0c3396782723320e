# Solid (deal.II) tests. Their own main() initialises MPI for PETSc/SLEPc, so pdamp_add_test
# (which links gtest_main) does not fit. SolidModesLong.* (refinement 2, about a minute) is
# labelled `long`.
add_executable(test_fem_solid
  solid_test_main.cc
  solid_mesh_test.cc
  solid_modes_test.cc
  solid_explicit_test.cc
  solid_output_test.cc
)
pdamp_module_include_root(test_fem_solid tests PRIVATE)
target_link_libraries(test_fem_solid PRIVATE pd::fem_solid pdamp_dealii GTest::gtest pdamp_warnings)
target_compile_definitions(test_fem_solid PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.22)
  gtest_discover_tests(test_fem_solid DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Long.*"
                       PROPERTIES LABELS unit)
  gtest_discover_tests(test_fem_solid DISCOVERY_TIMEOUT 60 TEST_FILTER "*Long.*"
                       PROPERTIES LABELS long)
else()
  gtest_discover_tests(test_fem_solid DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()
