add_subdirectory(plugins)

# Runtime test suites, mirroring core/runtime. Label 'rt' marks the suites
# that the ThreadSanitizer build runs (buffers and executors).
ganglion_add_test(NAME runtime_component_test SOURCES component_test.cpp
  LIBS ganglion::runtime)
ganglion_add_test(NAME runtime_params_test SOURCES params_test.cpp
  LIBS ganglion::runtime)
ganglion_add_test(NAME runtime_graph_test SOURCES graph_test.cpp
  LIBS ganglion::runtime)
ganglion_add_test(NAME runtime_channel_test SOURCES channel_test.cpp
  LIBS ganglion::runtime LABELS rt)
ganglion_add_test(NAME runtime_spsc_ring_test SOURCES spsc_ring_test.cpp
  LIBS ganglion::runtime LABELS rt)
ganglion_add_test(NAME runtime_latest_value_test SOURCES latest_value_test.cpp
  LIBS ganglion::runtime LABELS rt)
ganglion_add_test(NAME runtime_deterministic_executor_test SOURCES deterministic_executor_test.cpp
  LIBS ganglion::runtime LABELS rt)
ganglion_add_test(NAME runtime_graph_loader_test SOURCES graph_loader_test.cpp
  LIBS ganglion::runtime)
ganglion_add_test(NAME runtime_plugin_registry_test SOURCES plugin_registry_test.cpp
  LIBS ganglion::runtime)
foreach(t runtime_graph_loader_test runtime_plugin_registry_test)
  add_dependencies(${t} ganglion_test_plugins ganglion_controllers)
  target_compile_definitions(${t} PRIVATE
    GANGLION_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
    GANGLION_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
endforeach()
ganglion_add_test(NAME runtime_realtime_executor_test SOURCES realtime_executor_test.cpp
  LIBS ganglion::runtime LABELS rt)
ganglion_add_test(NAME runtime_latency_histogram_test SOURCES latency_histogram_test.cpp
  LIBS ganglion::runtime)
