// libFuzzer target: a graph config (YAML bytes) through everything `ganglion
// check` does: load and flatten, build with the standard plugins (types,
// parameters, connections, service sections), finalize, activate and
// deactivate every component. The only acceptable outcome besides success is a
// ConfigError (a clear message): any other exception, a crash, a leak or a
// sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_support.hpp"
#include "runtime/errors.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"
#include "runtime/plugin_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ganglion;
  static PluginRegistry registry;  // plugins stay loaded across inputs, as in one process
  const std::filesystem::path file = fuzz::scratch_file("config.yaml");
  fuzz::write_file(file, data, size);
  try {
    const GraphSpec spec = load_graph_spec(file);
    // Only the standard plugins, by name: a path could dlopen any library on the machine.
    for (const std::string& p : spec.plugins) {
      if (p.find('/') != std::string::npos) return 0;
    }
    const auto graph = build_graph(spec, registry);
    check_activation(spec, *graph);
  } catch (const ConfigError&) {
    // The expected outcome of a bad config: a message naming what is wrong.
  }
  return 0;
}
