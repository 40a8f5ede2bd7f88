# The mass-spring-damper demo (seed 000): configs/mass_spring.yaml run
# through the plugin loader. A library the tests reuse, and ganglion-demo.
add_library(ganglion_demo_mass_spring STATIC mass_spring.cpp)
target_include_directories(ganglion_demo_mass_spring PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(ganglion_demo_mass_spring PUBLIC ganglion::runtime ganglion::robotics)
target_compile_definitions(ganglion_demo_mass_spring PRIVATE
  GANGLION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
# The plugins the config names must be built before the demo runs.
add_dependencies(ganglion_demo_mass_spring ganglion_sim ganglion_controllers ganglion_planners)
ganglion_strict_warnings(ganglion_demo_mass_spring)

add_executable(ganglion-demo mass_spring_demo.cpp)
target_link_libraries(ganglion-demo PRIVATE ganglion_demo_mass_spring)
ganglion_strict_warnings(ganglion-demo)
