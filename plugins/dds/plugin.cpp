// The ganglion_dds plugin: the `dds` service (the Cyclone DDS bridge).
#include "runtime/plugin.hpp"
#include "bridge.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  ganglion::PluginDescriptor d{
      "ganglion_dds", GANGLION_PLUGIN_VERSION, ganglion::kRuntimeAbiVersion, {}};
  d.services.push_back(ganglion::dds::bridge_service_type());
  return d;
}

}  // namespace

GANGLION_PLUGIN(describe)
