# doctest suites, mirroring the source tree. Each suite is one executable
# registered with ctest; ctest labels let CI pick the sanitizer subsets.
find_package(doctest REQUIRED)

# Support library: doctest main, the allocation counter, seeded RNG helpers.
add_library(ganglion_test_support STATIC
  support/doctest_main.cpp
  support/alloc_counter.cpp)
target_include_directories(ganglion_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ganglion_test_support PUBLIC doctest::doctest Threads::Threads)
ganglion_strict_warnings(ganglion_test_support)

# Suites labelled 'rt' (buffers, executors, the real-time paths) are also
# collected in this target, which the ThreadSanitizer build compiles alone.
add_custom_target(ganglion_rt_tests)

# ganglion_add_test(NAME <name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
# Builds one doctest executable and registers it with ctest.
function(ganglion_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ganglion_test_support ${T_LIBS})
  ganglion_strict_warnings(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${T_ARGS})
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if("rt" IN_LIST T_LABELS)
    add_dependencies(ganglion_rt_tests ${T_NAME})
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(robotics)
add_subdirectory(runtime)
add_subdirectory(components)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/CMakeLists.txt)
  add_subdirectory(plugins)
endif()
if(GANGLION_WITH_MUJOCO)
  add_subdirectory(closed_loop)
endif()
if(GANGLION_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(demo)
endif()
