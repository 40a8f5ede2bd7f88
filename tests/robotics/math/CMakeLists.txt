ganglion_add_test(NAME robotics_math_orientation_test
  SOURCES orientation_test.cpp
  LIBS ganglion::robotics
  LABELS robotics)
ganglion_add_test(NAME robotics_math_lie_test
  SOURCES lie_test.cpp
  LIBS ganglion::robotics
  LABELS robotics)
