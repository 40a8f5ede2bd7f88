// A plugin that claims a different runtime ABI version.
#include "runtime/plugin.hpp"

namespace {
ganglion::PluginDescriptor describe() {
  return {"abi_mismatch", "9.9.9", ganglion::kRuntimeAbiVersion + 41, {}};
}
}  // namespace

GANGLION_PLUGIN(describe)
