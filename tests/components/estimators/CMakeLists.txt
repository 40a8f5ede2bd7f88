ganglion_add_test(NAME components_estimators_test
  SOURCES velocity_test.cpp
  LIBS ganglion::estimators_components
  LABELS components)
target_include_directories(components_estimators_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
