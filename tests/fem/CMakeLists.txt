pdamp_add_test(test_fem
  SOURCES
    parameters_test.cc
    beam_frequencies_test.cc
    lumped_modal_test.cc
    explicit_stepping_test.cc
    steady_state_test.cc
    steady_start_test.cc
    carried_body_test.cc
    attachment_test.cc
    modal_truncation_test.cc
    cavity_envelope_test.cc
    stability_probe_test.cc
  LIBS pd::fem)

if(PDAMP_WITH_DEALII)
  add_subdirectory(solid)
endif()
