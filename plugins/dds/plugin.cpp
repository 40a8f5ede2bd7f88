// The ganglion_dds plugin: the `dds` service (the Cyclone DDS bridge) and the
// `ganglion monitor` command.
#include "runtime/plugin.hpp"
#include "bridge.hpp"
#include "monitor.hpp"

namespace {

ganglion::PluginDescriptor describe() {
  ganglion::PluginDescriptor d{
      "ganglion_dds", GANGLION_PLUGIN_VERSION, ganglion::kRuntimeAbiVersion, {}};
  d.services.push_back(ganglion::dds::bridge_service_type());
  d.commands.push_back({nullptr, "monitor",
                        "watch a DDS domain: list, echo TOPIC, status (see 'ganglion monitor "
                        "--help')",
                        &ganglion::dds::monitor_main});
  return d;
}

}  // namespace

GANGLION_PLUGIN(describe)
