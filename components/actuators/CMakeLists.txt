# actuators: the component classes (a library tests link directly) and the
# ganglion_actuators plugin that exports them.
add_library(ganglion_actuators_components STATIC limits.cpp)
add_library(ganglion::actuators_components ALIAS ganglion_actuators_components)
target_include_directories(ganglion_actuators_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_actuators_components PUBLIC ganglion::runtime ganglion::robotics)
set_target_properties(ganglion_actuators_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_actuators_components)

ganglion_add_plugin(ganglion_actuators SOURCES plugin.cpp LIBS ganglion_actuators_components)
