// libFuzzer target: the value of `--set component.param=VALUE` (and the
// key), applied to a shipped config and built, as `ganglion check FILE --set
// ...` does. Only a ConfigError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "runtime/errors.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"
#include "runtime/plugin_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ganglion;
  static PluginRegistry registry;
  const std::string assignment(reinterpret_cast<const char*>(data), size);
  try {
    const GraphSpec spec =
        load_graph_spec(std::string(GANGLION_CONFIG_DIR) + "/mass_spring.yaml", {assignment});
    const auto graph = build_graph(spec, registry);
    check_activation(spec, *graph);
  } catch (const ConfigError&) {
  }
  return 0;
}
