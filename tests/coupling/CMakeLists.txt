pdamp_add_test(test_coupling
  SOURCES parameters_test.cc sweep_plan_test.cc sweep_refinement_test.cc sweep_rounds_test.cc steady_coverage_test.cc point_fields_test.cc coupled_run_test.cc ledger_guard_test.cc checkpoint_test.cc fill_characterization_test.cc fill_map_test.cc step_check_test.cc answer_error_test.cc start_reach_test.cc
  LIBS pd::coupling)
