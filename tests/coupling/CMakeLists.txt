pdamp_add_test(test_coupling
  SOURCES parameters_test.cc
  LIBS pd::coupling)
