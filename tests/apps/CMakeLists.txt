ganglion_add_test(NAME apps_ganglion_cli_test SOURCES ganglion_cli_test.cpp
  LIBS ganglion_cli)
add_dependencies(apps_ganglion_cli_test ganglion_test_plugins
  ganglion_sim ganglion_controllers ganglion_planners ganglion_actuators)
target_compile_definitions(apps_ganglion_cli_test PRIVATE
  GANGLION_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/tests/runtime/configs"
  GANGLION_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/runtime/plugins"
  GANGLION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
