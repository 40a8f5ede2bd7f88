# Orientation and rigid-motion maths: what Eigen's geometry module lacks.
target_sources(ganglion_robotics PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/orientation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lie.cpp)
