# planners: the component classes (a library tests link directly) and the
# ganglion_planners plugin that exports them.
add_library(ganglion_planners_components STATIC step.cpp joint_trajectory.cpp cartesian_path.cpp)
add_library(ganglion::planners_components ALIAS ganglion_planners_components)
target_include_directories(ganglion_planners_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_planners_components PUBLIC ganglion::runtime ganglion::robotics)
set_target_properties(ganglion_planners_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_planners_components)

ganglion_add_plugin(ganglion_planners SOURCES plugin.cpp LIBS ganglion_planners_components)
