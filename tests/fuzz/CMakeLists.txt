# Seeded mutation fuzzers (ctest label `fuzz`, not `unit`: docs/tests.md). fuzz_inputs needs no
# deal.II (frequency lists, LAMMPS start files) and runs in every build, the sanitizer build of
# .ci/run included; fuzz_parameter_file (case files, --set overrides, the start file through the
# program's fill) needs deal.II. Each runs PDAMP_FUZZ_SECONDS (default 30 s) from the fixed seed
# of fuzz_harness.h; a finding fails the test and names the seed and input to replay.
set(PDAMP_FUZZ_CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz_corpus)
set(PDAMP_FUZZ_FINDINGS ${CMAKE_CURRENT_BINARY_DIR}/findings)
file(MAKE_DIRECTORY ${PDAMP_FUZZ_FINDINGS})

# pdamp_add_fuzz(NAME SOURCES... LIBS ...): one fuzzer, registered as the ctest NAME, label fuzz.
function(pdamp_add_fuzz name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Threads::Threads pdamp_warnings)
  target_compile_definitions(${name} PRIVATE PDAMP_FUZZ_CORPUS="${PDAMP_FUZZ_CORPUS}")
  add_test(NAME ${name} COMMAND ${name} --findings ${PDAMP_FUZZ_FINDINGS})
  # The run's own budget is 30 s (fuzz_harness.h); the timeout only catches a harness that does
  # not stop (its watchdog ends a hung input after 1 s).
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

find_package(Threads REQUIRED)
pdamp_add_fuzz(fuzz_inputs SOURCES fuzz_inputs.cc LIBS pd::dem)
if(PDAMP_WITH_DEALII)
  pdamp_add_fuzz(fuzz_parameter_file SOURCES fuzz_parameter_file.cc LIBS pdamp_app pdamp_dealii)
endif()
