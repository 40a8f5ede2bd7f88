# Suites of the bridge plugins, one folder per plugin.
foreach(bridge mujoco dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bridge}/CMakeLists.txt)
    add_subdirectory(${bridge})
  endif()
endforeach()
