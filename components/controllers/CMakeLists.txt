# controllers: the component classes (a library tests link directly) and the
# ganglion_controllers plugin that exports them.
add_library(ganglion_controllers_components STATIC
  pd.cpp pid.cpp pd_gravity.cpp computed_torque.cpp
  feedforward_pd.cpp opspace_pd_gravity.cpp opspace_inverse_dynamics.cpp)
add_library(ganglion::controllers_components ALIAS ganglion_controllers_components)
target_include_directories(ganglion_controllers_components PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(ganglion_controllers_components PUBLIC ganglion::component_kit)
set_target_properties(ganglion_controllers_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ganglion_strict_warnings(ganglion_controllers_components)

ganglion_add_plugin(ganglion_controllers SOURCES plugin.cpp LIBS ganglion_controllers_components)
