# apps: the pdamp program. deal.II is compiled in few translation units (parameter_file.cc,
# results_file.cc, mpi_session.cc; ~13 s each): everything else includes only our plain headers.
# The solid models come from pd::fem_solid (fem/solid/), whose headers are deal.II-free too.

# build_info.cc is rewritten on every build with the current git commit and dirty flag.
set(PDAMP_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
add_custom_target(pdamp_build_info
  BYPRODUCTS ${PDAMP_BUILD_INFO}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PDAMP_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_build_info.cmake
  COMMENT "Recording git commit in build_info.cc")

add_library(pdamp_app STATIC
  session/checkpointing.cc
  session/job_runner.cc
  setup/structure_builder.cc
  commands/command_bench.cc
  commands/command_characterize.cc
  commands/command_impact.cc
  commands/command_modes.cc
  commands/command_params.cc
  commands/command_predict.cc
  commands/command_run.cc
  commands/command_shake.cc
  commands/command_studies.cc
  commands/command_sweep.cc
  output/case_resolution.cc
  output/characterization_results.cc
  output/json.cc
  output/modes_output.cc
  session/lammps_peer.cc
  session/mpi_session.cc
  setup/parameter_file.cc
  output/particle_snapshots.cc
  session/platform_info.cc
  output/point_summary.cc
  session/progress.cc
  output/results_file.cc
  output/run_output.cc
  output/run_series.cc
  output/shake_output.cc
  output/predicted_sweep.cc
  output/step_check_results.cc
  output/sweep_results.cc
  session/run_context.cc
  output/uff.cc
  output/uff_export.cc
  session/work_queue.cc
  ${PDAMP_BUILD_INFO}
)
add_dependencies(pdamp_app pdamp_build_info)
pdamp_module_include_root(pdamp_app apps PUBLIC)
target_link_libraries(pdamp_app PUBLIC pd::coupling pd::fem_solid PRIVATE pdamp_dealii pdamp_warnings)
# The shipped start files and LAMMPS deck of `pdamp bench`, found beside the sources it was built from.
target_compile_definitions(pdamp_app PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(pdamp main.cc)
target_link_libraries(pdamp PRIVATE pdamp_app pdamp_warnings)
