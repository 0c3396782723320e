# Generated reference check: a page of docs/reference/ must be the exact output of the pdamp
# command that generates it (`pdamp params`: docs/reference/parameters.prm, every entry with its
# value, default, unit and help; `pdamp params --fields`: docs/reference/point_fields.md), so
# that the page cannot drift from the program.
#
#   cmake -DPDAMP=build/apps/pdamp -DREFERENCE=docs/reference/parameters.prm [-DARGS="params"] \
#         -P scripts/check_generated_reference.cmake
#
# The program's output is compared byte for byte with the page; on a difference the message says
# how to see it and how to regenerate the page.
if(NOT DEFINED ARGS)
  set(ARGS params)
endif()
separate_arguments(ARGS)
string(REPLACE ";" " " shown_args "${ARGS}")
if(NOT PDAMP OR NOT REFERENCE)
  message(FATAL_ERROR "usage: cmake -DPDAMP=<pdamp binary> -DREFERENCE=<parameters.prm> "
                      "-P check_generated_reference.cmake")
endif()
file(RELATIVE_PATH shown_reference "${CMAKE_CURRENT_LIST_DIR}/.." "${REFERENCE}")
set(regenerate "regenerate it: build/apps/pdamp ${shown_args} > ${shown_reference}")
if(NOT EXISTS "${REFERENCE}")
  message(FATAL_ERROR "${REFERENCE} does not exist; ${regenerate}")
endif()
execute_process(COMMAND "${PDAMP}" ${ARGS}
                OUTPUT_VARIABLE generated ERROR_VARIABLE errors RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "`${PDAMP} ${shown_args}` failed (exit ${rc}): ${errors}")
endif()
file(READ "${REFERENCE}" committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "${REFERENCE} is not the output of `pdamp ${shown_args}` (see the difference with "
                      "`diff <(${PDAMP} ${shown_args}) ${REFERENCE}`); ${regenerate}")
endif()
message(STATUS "${REFERENCE} is the output of `pdamp ${shown_args}`")
