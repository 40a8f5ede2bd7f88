// The ganglion_mujoco plugin: the MuJoCo simulated robot.
#include "runtime/plugin.hpp"
#include "mujoco/mujoco_robot.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  using ganglion::plugins::MujocoRobot;
  return {"ganglion_mujoco",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<MujocoRobot>()}};
}

}  // namespace

GANGLION_PLUGIN(describe)
