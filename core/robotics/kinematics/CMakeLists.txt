# Forward kinematics, Jacobians, inverse kinematics.
target_sources(ganglion_robotics PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/forward_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/jacobian.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/jacobian_derivative.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analytical_jacobian.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/manipulability.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/inverse_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analytic_ik.cpp)
