// The ganglion_sensors plugin: the standard sensors components.
#include "runtime/plugin.hpp"
#include "sensors/encoder.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_sensors",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<Encoder>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
