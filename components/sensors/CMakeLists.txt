# sensors: the component classes (a library tests link directly) and the
# ganglion_sensors plugin that exports them.
add_library(ganglion_sensors_components STATIC encoder.cpp)
add_library(ganglion::sensors_components ALIAS ganglion_sensors_components)
target_include_directories(ganglion_sensors_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_sensors_components PUBLIC ganglion::runtime ganglion::robotics)
set_target_properties(ganglion_sensors_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_sensors_components)

ganglion_add_plugin(ganglion_sensors SOURCES plugin.cpp LIBS ganglion_sensors_components)
