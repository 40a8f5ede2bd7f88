# Suites of the standard components, one folder per role.
foreach(role sim sensors estimators kinematics planners controllers actuators supervisors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${role}/CMakeLists.txt)
    add_subdirectory(${role})
  endif()
endforeach()
