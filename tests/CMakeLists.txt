# GoogleTest suites, one executable per module, registered with ctest by gtest_discover_tests so
# that ctest lists every test case. Long studies carry the ctest label `long` and are left out of
# the default run (README: "Long studies").
find_package(GTest REQUIRED)
include(GoogleTest)

# pdamp_add_test(NAME SOURCES... LIBS ... [LABELS ...]): one test executable, its cases discovered
# by ctest with the given labels (default `unit`; long studies pass LABELS long).
function(pdamp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main pdamp_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
if(PDAMP_WITH_DEALII)
  add_subdirectory(apps)
endif()
