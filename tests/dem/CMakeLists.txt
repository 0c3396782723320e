pdamp_add_test(test_dem
  SOURCES parameters_test.cc
  LIBS pd::dem)
