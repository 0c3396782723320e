# Generated reference check: docs/reference/parameters.prm must be the exact output of
# `pdamp params` (every entry with its value, default, unit and help), so that the page cannot
# drift from the program.
#
#   cmake -DPDAMP=build/apps/pdamp -DREFERENCE=docs/reference/parameters.prm \
#         -P scripts/check_generated_reference.cmake
#
# The program's output is compared byte for byte with the page; on a difference the message says
# how to see it and how to regenerate the page.
if(NOT PDAMP OR NOT REFERENCE)
  message(FATAL_ERROR "usage: cmake -DPDAMP=<pdamp binary> -DREFERENCE=<parameters.prm> "
                      "-P check_generated_reference.cmake")
endif()
set(regenerate "regenerate it: build/apps/pdamp params > docs/reference/parameters.prm")
if(NOT EXISTS "${REFERENCE}")
  message(FATAL_ERROR "${REFERENCE} does not exist; ${regenerate}")
endif()
execute_process(COMMAND "${PDAMP}" params
                OUTPUT_VARIABLE generated ERROR_VARIABLE errors RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "`${PDAMP} params` failed (exit ${rc}): ${errors}")
endif()
file(READ "${REFERENCE}" committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "${REFERENCE} is not the output of `pdamp params` (see the difference with "
                      "`diff <(${PDAMP} params) ${REFERENCE}`); ${regenerate}")
endif()
message(STATUS "${REFERENCE} is the output of `pdamp params`")
