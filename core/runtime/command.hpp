#pragma once
/// @file command.hpp
/// Commands: subcommands of the `ganglion` program that a plugin provides,
/// so that the program needs nothing of the systems they talk to. The DDS
/// plugin provides `ganglion monitor`; without that plugin (a build with
/// GANGLION_WITH_DDS=OFF) the command does not exist and the program never
/// links Cyclone DDS.

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace ganglion {

/// A subcommand, as a plugin declares it.
struct CommandType {
  /// Set by the registry: the plugin that provides the command. Declared
  /// first so that it is released last (`main` is code of the plugin).
  std::shared_ptr<const void> library;
  std::string name;  ///< the word after `ganglion`: "monitor"
  std::string doc;   ///< one line for the program's usage
  /// Runs `ganglion <name> <args...>`; returns the exit code (0 ok, 1
  /// failure, 2 usage error). May throw; the registry turns what it throws
  /// into a ConfigError of the runtime before the plugin could go away.
  std::function<int(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)>
      main;
};

}  // namespace ganglion
