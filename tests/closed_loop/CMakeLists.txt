# Closed loops in MuJoCo, deterministic mode: the configs in configs/ run as
# users run them, with the properties the control laws promise.
foreach(robot panda rrp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${robot}/CMakeLists.txt)
    add_subdirectory(${robot})
  endif()
endforeach()
