// The ganglion_actuators plugin: the standard actuator components.
#include "runtime/plugin.hpp"
#include "actuators/limits.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_actuators",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<Limits>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
