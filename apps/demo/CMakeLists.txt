# The mass-spring-damper demo (seed 000): a library the tests reuse, and
# the ganglion-demo executable.
add_library(ganglion_demo_mass_spring STATIC mass_spring.cpp)
target_include_directories(ganglion_demo_mass_spring PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(ganglion_demo_mass_spring PUBLIC
  ganglion::sim_components ganglion::controllers_components ganglion::planners_components)
ganglion_strict_warnings(ganglion_demo_mass_spring)

add_executable(ganglion-demo mass_spring_demo.cpp)
target_link_libraries(ganglion-demo PRIVATE ganglion_demo_mass_spring)
ganglion_strict_warnings(ganglion-demo)
