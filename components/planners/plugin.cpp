// The ganglion_planners plugin: the standard planners components.
#include "planners/step.hpp"
#include "runtime/plugin.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_planners", GANGLION_PLUGIN_VERSION, ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<Step>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
