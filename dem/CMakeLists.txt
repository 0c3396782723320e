# dem: particles, contact laws, walls, neighbour search, integration. Eigen + std only.

add_library(pdamp_dem
  parameters.cc
  particles.cc
  contact_kinematics.cc
  box_cavity.cc
  neighbour_grid.cc
  gap_bins.cc
  step_kernels.cc
  contact_kernels.cc
  kick_tables.cc
  full_step_velocities.cc
  contact_law_registry.cc
  hertz_tsuji_normal.cc
  initial_fill.cc
  impact.cc
  step_accuracy.cc
  step_envelopes.cc
  impact_bound.cc
  ledger_guard.cc
  shake.cc
  settle.cc
)
add_library(pd::dem ALIAS pdamp_dem)
pdamp_module_include_root(pdamp_dem dem PUBLIC)
target_link_libraries(pdamp_dem PUBLIC pd::core PRIVATE pdamp_warnings)
# sqrt() need not set errno: without this GCC guards every sqrt in the contact loops with a branch.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pdamp_dem PRIVATE -fno-math-errno)
endif()
# The contact kernels' selects (stick or slip, ...) become vector blends only when the compiler may
# evaluate both sides: it must not assume that a floating-point operation can trap. Values and
# rounding are unchanged (no reassociation, no contraction): the kernels give the per-contact
# laws' bits (tests/dem/contact_kernels_test.cc).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(contact_kernels.cc PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
endif()
