# Layering check (docs/code-structure.md section 1): a module may include only the modules below it.
#   core       -> (nothing of the project)
#   dem, fem   -> core
#   fem/solid  -> core, fem          (the deal.II solid: fem itself never includes it)
#   coupling   -> core, dem, fem     (the solid reaches a run through fem's Structure interface)
#   apps       -> everything
# An include is attributed to the module of the file it names: "dem/particles.h" names dem, "fem/solid/solid_factory.h"
# names fem/solid, and a relative include ("../dem/x.h", "./x.h", "x.h") names the file it resolves
# to from the including file's folder, so a relative path cannot step around the check. Includes
# that resolve outside the project's modules (Eigen, the standard library, deal.II) are not checked.
# Run as `cmake -DROOT=<source tree> -P scripts/check_layering.cmake`; it lists every forbidden
# include as file and fails (non-zero exit) if there is one. ctest runs it on the tree
# (`layering`) and on a planted tree with one violation of each kind
# (`layering_detects_planted_include`).
cmake_minimum_required(VERSION 3.18)
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layering: pass -DROOT=<source tree>")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

# Longest first, so that fem/solid/... is matched before fem/...
set(modules fem/solid core dem fem coupling apps)
set(allowed_core core)
set(allowed_dem core dem)
set(allowed_fem core fem)
set(allowed_fem/solid core fem fem/solid)
set(allowed_coupling core dem fem coupling)
set(allowed_apps ${modules})

# module_of(PATH OUT): the module a repository-relative path belongs to, or "" if none.
function(module_of path out)
  set(found "")
  foreach(m IN LISTS modules)
    string(LENGTH "${m}/" n)
    string(SUBSTRING "${path}" 0 ${n} head)
    if(head STREQUAL "${m}/")
      set(found "${m}")
      break()
    endif()
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

set(n_bad 0)
set(n_files 0)
foreach(top core dem fem coupling apps)
  file(GLOB_RECURSE sources LIST_DIRECTORIES false
       ${ROOT}/${top}/*.h ${ROOT}/${top}/*.cc ${ROOT}/${top}/*.cpp)
  foreach(source IN LISTS sources)
    math(EXPR n_files "${n_files} + 1")
    file(RELATIVE_PATH shown ${ROOT} ${source})
    module_of("${shown}" module)
    get_filename_component(folder "${source}" DIRECTORY)
    file(STRINGS ${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]*)[\">].*" "\\1" target "${line}")
      # Resolve: a quoted include that exists beside the file, or any path starting with ./ or
      # ../, is taken from the file's folder; otherwise it is a path from an include root.
      set(named "${target}")
      if(target MATCHES "^\\.\\.?/" OR (line MATCHES "\"" AND EXISTS "${folder}/${target}"))
        get_filename_component(resolved "${folder}/${target}" ABSOLUTE)
        file(RELATIVE_PATH named ${ROOT} ${resolved})
      endif()
      module_of("${named}" included)
      if(included AND NOT included IN_LIST allowed_${module})
        message("${shown}: ${module}/ may not include ${target} (${included}/; allowed: ${allowed_${module}})")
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
