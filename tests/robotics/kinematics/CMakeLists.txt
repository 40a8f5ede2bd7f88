# Orocos KDL is a test oracle only (third_party_notes/orocos_kdl.md); the library never links it.
find_package(orocos_kdl REQUIRED)

ganglion_add_test(NAME robotics_kinematics_test
  SOURCES forward_kinematics_test.cpp jacobian_test.cpp jacobian_derivative_test.cpp
    analytical_jacobian_test.cpp manipulability_test.cpp analytic_ik_test.cpp inverse_kinematics_test.cpp
  LIBS ganglion::robotics ${orocos_kdl_LIBRARIES}
  LABELS robotics)
target_include_directories(robotics_kinematics_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(robotics_kinematics_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(robotics_kinematics_test PRIVATE
  GANGLION_MODELS_DIR="${GANGLION_MODELS_DIR}")
