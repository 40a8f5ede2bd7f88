#pragma once
/// @file plugin.hpp
/// The plugin ABI. A plugin is a shared library that exports one entry
/// point, `ganglion_plugin`, through Boost.DLL:
///
///     ganglion::PluginDescriptor describe() {
///       return {"my_controllers", "1.0.0", ganglion::kRuntimeAbiVersion,
///               {ganglion::component_type<MyController>()}};
///     }
///     GANGLION_PLUGIN(describe)
///
/// The loader checks `abi_version` against the runtime it runs with and
/// refuses a mismatch. Build plugins with the CMake function
/// `ganglion_add_plugin(NAME SOURCES ...)`, in tree or out of tree.

#include <boost/dll/alias.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/component_type.hpp"
#include "runtime/version.hpp"

namespace ganglion {

/// What a plugin declares about itself.
struct PluginDescriptor {
  std::string name;                  ///< plugin name, e.g. "ganglion_controllers"
  std::string version;               ///< the plugin's own version
  std::uint32_t abi_version = 0;     ///< kRuntimeAbiVersion the plugin was built against
  std::vector<ComponentType> types;  ///< component types, role-prefixed names
};

/// Signature of the entry point.
using PluginEntryPoint = PluginDescriptor();

/// Name of the exported entry point.
inline constexpr const char* kPluginEntryPoint = "ganglion_plugin";

}  // namespace ganglion

/// Exports `function` (a PluginDescriptor() function) as the plugin's entry point.
#define GANGLION_PLUGIN(function) BOOST_DLL_ALIAS(function, ganglion_plugin)
