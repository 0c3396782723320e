pdamp_add_test(test_dem
  SOURCES parameters_test.cc
          contact_law_test.cc
          hertz_impact_test.cc
          olson_test.cc
          friction_test.cc
          ledger_test.cc shake_cycles_test.cc restitution_damping_test.cc
          history_test.cc
          particle_view_test.cc
          carry_test.cc
          neighbour_test.cc
          fill_test.cc
          cavity_motion_test.cc
          step_kernels_test.cc
          contact_kernels_test.cc
          step_accuracy_test.cc
          impact_bound_test.cc
          contact_guard_test.cc
          ledger_guard_test.cc
  LIBS pd::dem)

# Long studies (ctest -L long): the 512-sphere bed at 10 g, 10^5 spheres.
pdamp_add_test(test_dem_long
  SOURCES long_test.cc
  LIBS pd::dem
  LABELS long)
