# Suites of the actuators components.
ganglion_add_test(NAME components_actuators_test
  SOURCES limits_test.cpp
  LIBS ganglion::actuators_components
  LABELS components)
target_include_directories(components_actuators_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/components ${PROJECT_SOURCE_DIR}/tests/robotics)
target_compile_definitions(components_actuators_test PRIVATE
  GANGLION_MODELS_DIR="${PROJECT_SOURCE_DIR}/configs/models")
