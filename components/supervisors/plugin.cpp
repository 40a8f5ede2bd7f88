// The ganglion_supervisors plugin: the standard supervisors components.
#include "runtime/plugin.hpp"
#include "supervisors/state_monitor.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_supervisors",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<StateMonitor>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
