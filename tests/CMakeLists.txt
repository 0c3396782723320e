# GoogleTest suites, one executable per module, registered with ctest by gtest_discover_tests so
# that ctest lists every test case. Long studies carry the ctest label `long` and are left out of
# the default run (docs/tests.md).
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
  pdamp_module_include_root(${name} tests PRIVATE)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main pdamp_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# The module layering (scripts/check_layering.cmake): on the source tree, and on a planted tree
# with one forbidden include of each kind (relative paths and fem -> fem/solid among them) and
# allowed ones beside them; it must name exactly the forbidden ones.
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/check_layering.cmake)
set(planted ${CMAKE_CURRENT_BINARY_DIR}/layering_planted)
file(WRITE ${planted}/core/a.h "#include \"dem/particles.h\"\n")
file(WRITE ${planted}/dem/b.cc "#include \"core/constants.h\"\n#include \"fem/structure.h\"\n")
file(WRITE ${planted}/fem/c.h "#include <Eigen/Core>\n#  include \"dem/stepper.h\"\n")
file(WRITE ${planted}/coupling/d.cc "#include \"dem/stepper.h\"\n#include \"apps/output/json.h\"\n")
file(WRITE ${planted}/apps/e.cc "#include \"coupling/frequency_point.h\"\n")
file(WRITE ${planted}/fem/f.cc "#include \"../dem/particles.h\"\n#include \"../core/constants.h\"\n")
file(WRITE ${planted}/fem/g.h "#include \"fem/solid/solid_factory.h\"\n")
file(WRITE ${planted}/fem/solid/h.cc "#include \"../structure.h\"\n#include \"../../coupling/sweep_plan.h\"\n")
add_test(NAME layering_detects_planted_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${planted} -P ${PROJECT_SOURCE_DIR}/scripts/check_layering.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)
# The exit code is not checked once a pass expression is set: the expression names all seven.
set_tests_properties(layering_detects_planted_include PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "core/a.h: core/ may not include dem/particles.h.*dem/b.cc: dem/ may not include fem/structure.h.*fem/c.h: fem/ may not include dem/stepper.h.*fem/f.cc: fem/ may not include ../dem/particles.h.*fem/g.h: fem/ may not include fem/solid/solid_factory.h.*fem/solid/h.cc: fem/solid/ may not include ../../coupling/sweep_plan.h.*coupling/d.cc: coupling/ may not include apps/output/json.h.*7 forbidden include")

# Structure models and sweep modes compared as strings (scripts/check_option_strings.cmake): the
# tree, and a planted tree with one comparison of each order, which it must name, beside an
# assignment of a keyword and a comparison of another option's keyword, which it must not.
add_test(NAME option_strings
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/check_option_strings.cmake)
set(planted_options ${CMAKE_CURRENT_BINARY_DIR}/option_strings_planted)
file(WRITE ${planted_options}/fem/a.cc "if (model == \"eb-modal\") return;\nmass = \"lumped\";\n")
file(WRITE ${planted_options}/apps/b.cc "bool c = \"fresh\" != mode;\nif (law == \"olson\") return;\n")
add_test(NAME option_strings_detects_planted
         COMMAND ${CMAKE_COMMAND} -DROOT=${planted_options} -P ${PROJECT_SOURCE_DIR}/scripts/check_option_strings.cmake)
set_tests_properties(option_strings PROPERTIES LABELS unit)
set_tests_properties(option_strings_detects_planted PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "fem/a.cc: compares an option keyword as a string: if \\(model == \"eb-modal\"\\).*apps/b.cc: compares an option keyword as a string: bool c = \"fresh\" != mode.*2 keyword comparison")

# The paths the docs, comments and scripts cite exist, and no text cites an issue number
# (scripts/check_cited_paths.py): on the source tree, and on a planted tree with one missing path
# and one issue number, which it must name. The planted text is put together from variables so
# that this file itself cites neither.
add_test(NAME cited_paths
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_cited_paths.py ${PROJECT_SOURCE_DIR})
set(cited_planted ${CMAKE_CURRENT_BINARY_DIR}/cited_paths_planted)
set(planted_page no_such_page)
set(planted_number 7)
file(WRITE ${cited_planted}/docs/guide.md
     "The steps: docs/${planted_page}.md.\nAs asked in issue ${planted_number}.\n")
add_test(NAME cited_paths_detects_planted
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_cited_paths.py ${cited_planted})
set_tests_properties(cited_paths PROPERTIES LABELS unit)
# The exit code is not checked once a pass expression is set: the expression names both.
set_tests_properties(cited_paths_detects_planted PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "docs/guide.md:1: cites docs/no_such_page.md, which does not exist.*docs/guide.md:2: cites an issue number.*2 finding")

# The parameter reference docs/reference/parameters.prm is the output of `pdamp params`
# (scripts/check_generated_reference.cmake), so that it cannot drift from the program. apps/ is
# added before tests/, so the target is known here when deal.II is on.
if(TARGET pdamp)
  add_test(NAME parameter_reference
           COMMAND ${CMAKE_COMMAND} -DPDAMP=$<TARGET_FILE:pdamp>
                   -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/reference/parameters.prm
                   -P ${PROJECT_SOURCE_DIR}/scripts/check_generated_reference.cmake)
  set_tests_properties(parameter_reference PROPERTIES LABELS unit)
  add_test(NAME point_fields_reference
           COMMAND ${CMAKE_COMMAND} -DPDAMP=$<TARGET_FILE:pdamp> "-DARGS=params --fields"
                   -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/reference/point_fields.md
                   -P ${PROJECT_SOURCE_DIR}/scripts/check_generated_reference.cmake)
  set_tests_properties(point_fields_reference PROPERTIES LABELS unit)
endif()

add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
if(PDAMP_WITH_DEALII)
  add_subdirectory(apps)
endif()

# Seeded mutation fuzzers of the input parsers (label `fuzz`, not part of `unit`).
add_subdirectory(fuzz)
