# The program as a user runs it (cli_test) and its results files (read back through deal.II; the
# solid's mode-shape files through /usr/bin/python3 with h5py, check_modes_files.py).
set(PDAMP_TEST_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${PDAMP_TEST_SCRATCH})

pdamp_add_test(test_apps
  SOURCES cli_test.cc dem_cli_test.cc export_cli_test.cc progress_test.cc results_file_test.cc solid_cli_test.cc
          step_cli_test.cc structure_cli_test.cc sweep_cli_test.cc bad_input_test.cc
          restart_test.cc sweep_table_test.cc characterize_cli_test.cc predict_cli_test.cc
          fill_model_cli_test.cc step_check_cli_test.cc
  LIBS pdamp_app pdamp_dealii)
target_compile_definitions(test_apps PRIVATE
  PDAMP_BINARY="$<TARGET_FILE:pdamp>"
  PDAMP_TEST_SCRATCH="${PDAMP_TEST_SCRATCH}"
  PDAMP_VERSION="${PROJECT_VERSION}"
  PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_apps pdamp)

# The characterize map's plot and slopes scripts on a quick map, and a prediction from it drawn
# beside a sweep (~3 s).
add_test(NAME characterize_plot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/characterize_plot.sh $<TARGET_FILE:pdamp> ${PROJECT_SOURCE_DIR}
                 ${PDAMP_TEST_SCRATCH}/characterize_plot)
set_tests_properties(characterize_plot PROPERTIES LABELS unit)

# The speed-accuracy study's quick parts (a), (d) and (e) end to end through `pdamp study` (~160 s:
# a study run on purpose, ctest -L long), from the build directory, not the repository root.
add_test(NAME speed_accuracy_quick
         COMMAND $<TARGET_FILE:pdamp> study speed-accuracy --quick --parts a,d,e
                 --out ${CMAKE_CURRENT_BINARY_DIR}/speed-accuracy)
set_tests_properties(speed_accuracy_quick PROPERTIES LABELS long TIMEOUT 900)

# The shake and run XDMF files as ParaView's Xdmf3 readers read them (points, cells, block names),
# where pvbatch is installed (Debian: paraview, python3-paraview); ~10 s, run on purpose.
find_program(PDAMP_PVBATCH pvbatch)
if(PDAMP_PVBATCH)
  add_test(NAME xdmf_in_paraview
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_in_paraview.sh $<TARGET_FILE:pdamp> ${PDAMP_PVBATCH}
                   ${CMAKE_CURRENT_BINARY_DIR}/xdmf_in_paraview)
  set_tests_properties(xdmf_in_paraview PROPERTIES LABELS long TIMEOUT 300)
endif()

# The validation table's band mean against a closed-form resonance (python3-numpy comes with
# python3-matplotlib).
add_test(NAME ValidationBandMean
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/band_mean_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(ValidationBandMean PROPERTIES LABELS unit TIMEOUT 60)

# The validation set's error budget on a sweep file whose lines are known (python3-h5py).
add_test(NAME ValidationErrorBudget
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/error_budget_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(ValidationErrorBudget PROPERTIES LABELS unit TIMEOUT 60)
