# Orocos KDL is a test oracle only (third_party_notes/orocos_kdl.md).
find_package(orocos_kdl REQUIRED)
ganglion_add_test(NAME components_kinematics_test
  SOURCES forward_kinematics_test.cpp
  LIBS ganglion::kinematics_components ${orocos_kdl_LIBRARIES}
  LABELS components)
target_include_directories(components_kinematics_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(components_kinematics_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
  ${PROJECT_SOURCE_DIR}/tests/robotics)
target_compile_definitions(components_kinematics_test PRIVATE
  GANGLION_MODELS_DIR="${PROJECT_SOURCE_DIR}/configs/models")
