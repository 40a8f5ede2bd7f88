# Standard components, one folder per role. Each role is a library of
# component classes (linked by tests and apps) and a plugin exporting them.
#
# ganglion_add_role(<role> SOURCES <files...>): the static library
# ganglion_<role>_components (alias ganglion::<role>_components) of the
# role's classes, on the component kit, and the plugin ganglion_<role> from
# the folder's plugin.cpp.
function(ganglion_add_role role)
  cmake_parse_arguments(R "" "" "SOURCES" ${ARGN})
  set(lib ganglion_${role}_components)
  add_library(${lib} STATIC ${R_SOURCES})
  add_library(ganglion::${role}_components ALIAS ${lib})
  target_include_directories(${lib} PUBLIC ${PROJECT_SOURCE_DIR}/components)
  target_link_libraries(${lib} PUBLIC ganglion::component_kit)
  set_target_properties(${lib} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  ganglion_strict_warnings(${lib})
  ganglion_add_plugin(ganglion_${role} SOURCES plugin.cpp LIBS ${lib})
endfunction()

foreach(role common sim sensors estimators kinematics planners controllers actuators supervisors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${role}/CMakeLists.txt)
    add_subdirectory(${role})
  endif()
endforeach()
