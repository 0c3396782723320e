# Keyword options are parsed once, where an input is read, and compared as enums after that
# (core/named_options.h): a structure model (fem/structure_model.h) or a sweep mode
# (coupling/sweep_mode.h) compared as a string anywhere in the program means a second list of
# names that can drift from the table. This lists every `== "keyword"` / `"keyword" !=` of those
# keywords in core/, dem/, fem/, coupling/ and apps/ and fails if there is one.
# Run as `cmake -DROOT=<source tree> -P scripts/check_option_strings.cmake`; ctest runs it on the
# tree (`option_strings`) and on a planted tree (`option_strings_detects_planted`).
cmake_minimum_required(VERSION 3.18)
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_option_strings: pass -DROOT=<source tree>")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

set(keywords "lumped|eb|eb-modal|solid|solid-modal|fresh|up|down|both")
set(compared "([=!]=[ \t]*\"(${keywords})\"|\"(${keywords})\"[ \t]*[=!]=)")

set(n_bad 0)
set(n_files 0)
foreach(top core dem fem coupling apps)
  file(GLOB_RECURSE sources LIST_DIRECTORIES false
       ${ROOT}/${top}/*.h ${ROOT}/${top}/*.cc ${ROOT}/${top}/*.cpp)
  foreach(source IN LISTS sources)
    math(EXPR n_files "${n_files} + 1")
    file(RELATIVE_PATH shown ${ROOT} ${source})
    file(STRINGS ${source} lines REGEX "${compared}")
    foreach(line IN LISTS lines)
      string(STRIP "${line}" line)
      message("${shown}: compares an option keyword as a string: ${line}")
      math(EXPR n_bad "${n_bad} + 1")
    endforeach()
  endforeach()
endforeach()

if(n_files EQUAL 0)
  message(FATAL_ERROR "check_option_strings: no sources under ${ROOT}")
endif()
if(n_bad GREATER 0)
  message(FATAL_ERROR "check_option_strings: ${n_bad} keyword comparison(s) in ${n_files} files")
endif()
message("check_option_strings: ${n_files} files, no structure model or sweep mode compared as a string")
