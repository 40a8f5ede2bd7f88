// The ganglion_controllers plugin: the standard controllers components.
#include "runtime/plugin.hpp"
#include "controllers/pd.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_controllers",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<Pd>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
