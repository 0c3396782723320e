# Layering check (README.md, "Layout"; docs/code-structure.md section 1): a module may include only the modules below it.
#   core     -> (nothing of the project)
#   dem, fem -> core
#   coupling -> core, dem, fem
#   apps     -> everything
# Run as `cmake -DROOT=<source tree> -P scripts/check_layering.cmake`; it lists every forbidden
# include as file:line and fails (non-zero exit) if there is one. ctest runs it on the tree
# (`layering`) and on a planted forbidden include (`layering_detects_planted_include`).
cmake_minimum_required(VERSION 3.18)
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layering: pass -DROOT=<source tree>")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

set(modules core dem fem coupling apps)
set(allowed_core core)
set(allowed_dem core dem)
set(allowed_fem core fem)
set(allowed_coupling core dem fem coupling)
set(allowed_apps ${modules})

set(n_bad 0)
set(n_files 0)
foreach(module IN LISTS modules)
  file(GLOB_RECURSE sources LIST_DIRECTORIES false
       ${ROOT}/${module}/*.h ${ROOT}/${module}/*.cc ${ROOT}/${module}/*.cpp)
  foreach(source IN LISTS sources)
    math(EXPR n_files "${n_files} + 1")
    file(STRINGS ${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    file(RELATIVE_PATH shown ${ROOT} ${source})
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]*)[\">].*" "\\1" target "${line}")
      string(REGEX MATCH "^[a-z_]+/" first "${target}")
      string(REGEX REPLACE "/$" "" first "${first}")
      if(first AND first IN_LIST modules AND NOT first IN_LIST allowed_${module})
        message("${shown}: ${module}/ may not include ${target} (allowed: ${allowed_${module}})")
        math(EXPR n_bad "${n_bad} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()

if(n_files EQUAL 0)
  message(FATAL_ERROR "check_layering: no sources under ${ROOT}")
endif()
if(n_bad GREATER 0)
  message(FATAL_ERROR "check_layering: ${n_bad} forbidden include(s) in ${n_files} files")
endif()
message("check_layering: ${n_files} files, module layering respected")
