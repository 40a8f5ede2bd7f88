# ganglion::robotics — robot models, kinematics, dynamics, trajectories and
# control laws on Eigen. Knows nothing of the runtime.
add_library(ganglion_robotics SHARED)
add_library(ganglion::robotics ALIAS ganglion_robotics)
set_target_properties(ganglion_robotics PROPERTIES EXPORT_NAME robotics)
target_include_directories(ganglion_robotics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ganglion>)
target_link_libraries(ganglion_robotics PUBLIC Eigen3::Eigen)
target_compile_features(ganglion_robotics PUBLIC cxx_std_20)
ganglion_strict_warnings(ganglion_robotics)

add_subdirectory(trajectory)

install(TARGETS ganglion_robotics EXPORT ganglionTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ganglion/robotics
        FILES_MATCHING PATTERN "*.hpp")
