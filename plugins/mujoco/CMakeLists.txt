# mujoco: the simulated robot (a library tests link directly) and the
# ganglion_mujoco plugin that exports it. MuJoCo 2.2 is Debian's libmujoco-dev
# (third_party_notes/mujoco.md), used headless: nothing here renders.
find_package(mujoco REQUIRED)

add_library(ganglion_mujoco_components STATIC mujoco_robot.cpp)
add_library(ganglion::mujoco_components ALIAS ganglion_mujoco_components)
target_include_directories(ganglion_mujoco_components PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(ganglion_mujoco_components
  PUBLIC ganglion::runtime ganglion::robotics mujoco::mujoco)
set_target_properties(ganglion_mujoco_components PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_mujoco_components)

ganglion_add_plugin(ganglion_mujoco SOURCES plugin.cpp LIBS ganglion_mujoco_components)
