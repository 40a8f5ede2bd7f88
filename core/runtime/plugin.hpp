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

#include "runtime/command.hpp"
#include "runtime/component_type.hpp"
#include "runtime/service.hpp"
#include "runtime/version.hpp"

namespace ganglion {

/// What a plugin declares about itself.
struct PluginDescriptor {
  std::string name;                   ///< plugin name, e.g. "ganglion_controllers"
  std::string version;                ///< the plugin's own version
  std::uint32_t abi_version = 0;      ///< kRuntimeAbiVersion the plugin was built against
  std::vector<ComponentType> types;   ///< component types, role-prefixed names
  std::vector<ServiceType> services;  ///< services, by the config section each handles
  std::vector<CommandType> commands;  ///< subcommands of the `ganglion` program

  PluginDescriptor() = default;
  /// `return {"name", "1.0.0", kRuntimeAbiVersion, {types...}};` (services optional).
  PluginDescriptor(std::string name_, std::string version_, std::uint32_t abi_version_,
                   std::vector<ComponentType> types_, std::vector<ServiceType> services_ = {})
      : name(std::move(name_)),
        version(std::move(version_)),
        abi_version(abi_version_),
        types(std::move(types_)),
        services(std::move(services_)) {}
};

/// Signature of the entry point.
using PluginEntryPoint = PluginDescriptor();

/// Name of the exported entry point.
inline constexpr const char* kPluginEntryPoint = "ganglion_plugin";

}  // namespace ganglion

/// Exports `function` (a PluginDescriptor() function) as the plugin's entry point.
#define GANGLION_PLUGIN(function) BOOST_DLL_ALIAS(function, ganglion_plugin)
