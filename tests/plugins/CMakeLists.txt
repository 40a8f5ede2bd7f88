# Suites of the bridge plugins, one folder per plugin.
foreach(d mujoco dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
