ganglion_add_test(NAME robotics_second_order_test SOURCES second_order_test.cpp
  LIBS ganglion::robotics)
