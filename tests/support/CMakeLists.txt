ganglion_add_test(NAME support_alloc_counter_test
  SOURCES alloc_counter_test.cpp
  LIBS Eigen3::Eigen
  LABELS rt)
