ganglion_add_test(NAME components_sensors_test
  SOURCES encoder_test.cpp
  LIBS ganglion::sensors_components
  LABELS components)
target_include_directories(components_sensors_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
