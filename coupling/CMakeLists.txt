# coupling: the cavity on the structure, coupled stepping, drive, steady state, sweeps.
add_library(pdamp_coupling
  answer_error.cc
  case_fill.cc
  case_parameters.cc
  case_structure.cc
  coupled_stepper.cc
  damped_structure.cc
  fill_characterization.cc
  fill_map.cc
  fill_prediction.cc
  fill_settling.cc
  frequency_point.cc
  harmonic_balance.cc
  parameters.cc
  point_fields.cc
  shaken_cavity.cc
  start_reach.cc
  step_check.cc
  step_choice.cc
  sweep_plan.cc
  sweep_refinement.cc
  sweep_rounds.cc
  transient_window.cc
)
add_library(pd::coupling ALIAS pdamp_coupling)
pdamp_module_include_root(pdamp_coupling coupling PUBLIC)
target_link_libraries(pdamp_coupling PUBLIC pd::dem pd::fem PRIVATE pdamp_warnings)
