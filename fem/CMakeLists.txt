# fem: structure models. The Eigen part (lumped, Euler-Bernoulli, modal reduction) is pdamp_fem;
# the deal.II solid model joins as its own library so that only it and its programs see deal.II.
add_library(pdamp_fem
  parameters.cc
  tip_body.cc
  carried_body.cc
  euler_bernoulli_beam.cc
  modal_data.cc
  modal_reduction.cc
  beam_model.cc
  linear_system.cc
  central_difference_structure.cc
  linear_structure.cc
  structure_factory.cc
  drive_calibration.cc
  harmonic_fit.cc
  modal_truncation.cc
  cavity_envelope.cc
  stability_probe.cc
  steady_state.cc
)
add_library(pd::fem ALIAS pdamp_fem)
pdamp_module_include_root(pdamp_fem fem PUBLIC)
target_link_libraries(pdamp_fem PUBLIC pd::core PRIVATE pdamp_warnings)

if(PDAMP_WITH_DEALII)
  add_subdirectory(solid)
endif()
