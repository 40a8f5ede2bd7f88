// The ganglion_kinematics plugin: the standard kinematics components.
#include "runtime/plugin.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using namespace ganglion::components;
  return {"ganglion_kinematics",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<ForwardKinematics>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
