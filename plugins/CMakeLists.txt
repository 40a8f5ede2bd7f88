# Plugins that bridge to other systems. (plugins/template is built out of
# tree against the installed package, see tests in scripts/test.sh.)
foreach(bridge mujoco dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bridge}/CMakeLists.txt)
    add_subdirectory(${bridge})
  endif()
endforeach()
