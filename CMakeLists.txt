# pdamp: particle-damper simulator (DEM + FE), see README.md.
cmake_minimum_required(VERSION 3.18)

# Release is the default: the Debug build of deal.II and of our inner loops is ~10x slower, and
# CMake's own default (empty = no optimisation) would silently give timings nobody can compare.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo)" FORCE)
endif()

project(pdamp VERSION 0.1.0 LANGUAGES CXX)

option(PDAMP_WITH_DEALII "Build the parts that need deal.II (parameter files, HDF5 output, solid FE, the pdamp program)" ON)
option(PDAMP_WERROR "Treat warnings in project code as errors (CI turns this on)" OFF)
option(PDAMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PDAMP_SANITIZE "Build project targets with AddressSanitizer and UndefinedBehaviorSanitizer (CI: build-asan)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ASan + UBSan on every target defined from here on (the project's own; imported libraries such as
# GTest and deal.II stay as installed). Any UB report aborts (no recovery), so a finding fails the
# test that hit it; frame pointers keep the reports' stacks whole.
if(PDAMP_SANITIZE)
  set(PDAMP_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${PDAMP_SANITIZE_FLAGS})
  add_link_options(${PDAMP_SANITIZE_FLAGS})
endif()

# Warnings for project targets only (third-party headers come in as SYSTEM includes).
add_library(pdamp_warnings INTERFACE)
target_compile_options(pdamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
if(PDAMP_WERROR)
  target_compile_options(pdamp_warnings INTERFACE -Werror)
endif()

if(PDAMP_WITH_DEALII)
  # deal.II brings its own MPI, PETSc, SLEPc and (parallel) HDF5: we use those and no other HDF5,
  # so that serial and parallel HDF5 libraries are never mixed in one program.
  find_package(deal.II 9.3 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
  if(NOT DEAL_II_WITH_HDF5)
    message(FATAL_ERROR "pdamp needs deal.II built with HDF5 (Debian's libdeal.ii-dev is)")
  endif()
  # One interface target instead of deal_ii_setup_target(): that macro uses the plain
  # target_link_libraries signature and adds `-g` to every deal.II translation unit. Debian
  # ships both flavours; Debug projects get libdeal.ii.g (with deal.II's Assert checks).
  include(${DEAL_II_TARGET_CONFIG})
  add_library(pdamp_dealii INTERFACE)
  target_include_directories(pdamp_dealii SYSTEM INTERFACE ${DEAL_II_INCLUDE_DIRS})
  target_compile_definitions(pdamp_dealii INTERFACE ${DEAL_II_USER_DEFINITIONS}
    $<IF:$<CONFIG:Debug>,${DEAL_II_USER_DEFINITIONS_DEBUG},${DEAL_II_USER_DEFINITIONS_RELEASE}>)
  target_link_libraries(pdamp_dealii INTERFACE
    $<IF:$<CONFIG:Debug>,${DEAL_II_TARGET_DEBUG},${DEAL_II_TARGET_RELEASE}>)
endif()

# pdamp_module_include_root(TARGET MODULE SCOPE): give TARGET an include root that holds only
# MODULE/ (a link to the module's source folder). Headers are included as "module/file.h"; since
# a target sees only the roots of the modules it links, an include across the layering
# (docs/code-structure.md section 1, checked by scripts/check_layering.cmake) does not compile.
function(pdamp_module_include_root target module scope)
  set(root ${PROJECT_BINARY_DIR}/include_roots/${module})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module} ${root}/${module} SYMBOLIC)
  target_include_directories(${target} ${scope} ${root})
endfunction()

add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
if(PDAMP_WITH_DEALII)
  add_subdirectory(apps)
endif()

if(PDAMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
