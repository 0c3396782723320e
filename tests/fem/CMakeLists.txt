pdamp_add_test(test_fem
  SOURCES parameters_test.cc
  LIBS pd::fem)
