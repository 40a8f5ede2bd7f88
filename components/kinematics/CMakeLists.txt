# kinematics: the component classes (a library tests link directly) and the
# ganglion_kinematics plugin that exports them.
add_library(ganglion_kinematics_components STATIC forward_kinematics.cpp)
add_library(ganglion::kinematics_components ALIAS ganglion_kinematics_components)
target_include_directories(ganglion_kinematics_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_kinematics_components PUBLIC ganglion::runtime ganglion::robotics)
set_target_properties(ganglion_kinematics_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_kinematics_components)

ganglion_add_plugin(ganglion_kinematics SOURCES plugin.cpp LIBS ganglion_kinematics_components)
