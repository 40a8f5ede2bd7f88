// The ganglion_planners plugin: the standard planners components.
#include "runtime/plugin.hpp"
#include "planners/step.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_planners",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<Step>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
