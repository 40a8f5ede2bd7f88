// The ganglion_sim plugin: the standard sim components.
#include "runtime/plugin.hpp"
#include "sim/point_mass.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_sim",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<PointMass>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
