# coupling: the cavity on the structure, coupled stepping, drive, steady state, sweeps.
add_library(pdamp_coupling
  coupled_stepper.cc
  frequency_point.cc
  parameters.cc
  sweep_plan.cc
)
add_library(pd::coupling ALIAS pdamp_coupling)
target_include_directories(pdamp_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_coupling PUBLIC pd::dem pd::fem PRIVATE pdamp_warnings)
