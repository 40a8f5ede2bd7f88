# estimators: the component classes (a library tests link directly) and the
# ganglion_estimators plugin that exports them.
add_library(ganglion_estimators_components STATIC velocity.cpp)
add_library(ganglion::estimators_components ALIAS ganglion_estimators_components)
target_include_directories(ganglion_estimators_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_estimators_components PUBLIC ganglion::runtime ganglion::robotics)
set_target_properties(ganglion_estimators_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_estimators_components)

ganglion_add_plugin(ganglion_estimators SOURCES plugin.cpp LIBS ganglion_estimators_components)
