# Standard components, one folder per role. Each role is a library of
# component classes (linked by tests and apps) and a plugin exporting them.
foreach(role common sim sensors estimators kinematics planners controllers actuators supervisors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${role}/CMakeLists.txt)
    add_subdirectory(${role})
  endif()
endforeach()
