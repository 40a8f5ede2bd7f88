# sim: the component classes (a library tests link directly) and the
# ganglion_sim plugin that exports them.
add_library(ganglion_sim_components STATIC point_mass.cpp)
add_library(ganglion::sim_components ALIAS ganglion_sim_components)
target_include_directories(ganglion_sim_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_sim_components PUBLIC ganglion::runtime ganglion::robotics)
set_target_properties(ganglion_sim_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_sim_components)

ganglion_add_plugin(ganglion_sim SOURCES plugin.cpp LIBS ganglion_sim_components)
