# The demos. Each is a library the tests reuse, and an executable.
#
# ganglion-demo: the Panda's operational-space reach in MuJoCo (configs/panda/reach.yaml),
# recorded, plotted and summarised.
if(GANGLION_WITH_MUJOCO)
  find_package(yaml-cpp REQUIRED)
  add_library(ganglion_demo_panda STATIC panda_reach.cpp)
  target_include_directories(ganglion_demo_panda PUBLIC ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(ganglion_demo_panda PUBLIC ganglion::runtime ganglion::robotics
    PRIVATE ganglion_cli yaml-cpp)
  target_compile_definitions(ganglion_demo_panda PRIVATE
    GANGLION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(ganglion_demo_panda ganglion_mujoco ganglion_kinematics ganglion_planners
    ganglion_controllers ganglion_actuators)
  ganglion_strict_warnings(ganglion_demo_panda)

  add_executable(ganglion-demo panda_reach_main.cpp)
  target_link_libraries(ganglion-demo PRIVATE ganglion_demo_panda)
  ganglion_strict_warnings(ganglion-demo)
endif()

# ganglion-demo-mass-spring: the mass-spring-damper (configs/mass_spring.yaml) through
# the plugin loader, against the closed form.
add_library(ganglion_demo_mass_spring STATIC mass_spring.cpp)
target_include_directories(ganglion_demo_mass_spring PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(ganglion_demo_mass_spring PUBLIC ganglion::runtime ganglion::robotics)
target_compile_definitions(ganglion_demo_mass_spring PRIVATE
  GANGLION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
# The plugins the config names must be built before the demo runs.
add_dependencies(ganglion_demo_mass_spring ganglion_sim ganglion_controllers ganglion_planners)
ganglion_strict_warnings(ganglion_demo_mass_spring)

add_executable(ganglion-demo-mass-spring mass_spring_main.cpp)
target_link_libraries(ganglion-demo-mass-spring PRIVATE ganglion_demo_mass_spring)
ganglion_strict_warnings(ganglion-demo-mass-spring)
