#pragma once
/// @file plugin_registry.hpp
/// Finds, loads and keeps plugins, and the component types they provide.
///
/// A plugin named in a config ("ganglion_controllers", or a path) is looked
/// for in this order: the directories the config lists (relative to the
/// config file), the directories of GANGLION_PLUGIN_PATH (colon-separated),
/// and the standard plugin directory next to the runtime library
/// (<libdir>/ganglion/plugins, in the build tree and in an install). A name
/// NAME matches the files libNAME.so, NAME.so and NAME.
///
/// Each failure has its own message: file not found (with the directories
/// searched), not a ganglion plugin (with the loader's own text), ABI
/// version mismatch (expected and found), a type name that two plugins
/// both provide, and an unknown type (with the nearest registered names).
/// Loaded libraries stay loaded while any component made from them lives.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runtime/plugin.hpp"

namespace ganglion {

/// A loaded plugin.
struct LoadedPlugin {
  std::string name;
  std::string version;
  std::filesystem::path path;
  std::vector<std::string> types;     ///< names of the types it provides
  std::vector<std::string> services;  ///< sections of the services it provides
  std::vector<std::string> commands;  ///< subcommands it provides
};

/// Registry of component types, from plugins or registered directly.
class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Directories searched after the config's own, in order.
  std::vector<std::filesystem::path> default_search_path() const;

  /// Finds the file of plugin `name` (a name or a path). `extra` directories
  /// are searched first. Throws ConfigError listing every directory searched.
  std::filesystem::path find(const std::string& name,
                             const std::vector<std::filesystem::path>& extra = {}) const;

  /// Loads the plugin at `path` and registers its types. Loading the same
  /// file twice is a no-op. Returns the plugin's record.
  const LoadedPlugin& load(const std::filesystem::path& path);

  /// Registers a type directly (tests, statically linked apps).
  void add(ComponentType type, const std::string& provider = "built-in");

  /// The type called `name`; throws ConfigError with suggestions if unknown.
  const ComponentType& type(const std::string& name) const;
  /// True if `name` is registered.
  bool has(const std::string& name) const;
  /// Every registered type name, sorted.
  std::vector<std::string> type_names() const;
  /// Registers a service directly (the runtime's own `record`, tests).
  void add_service(ServiceType type, const std::string& provider = "built-in");
  /// The service handling config section `section`; throws ConfigError with
  /// suggestions if no loaded plugin provides one.
  const ServiceType& service(const std::string& section) const;
  /// True if a service handles `section`.
  bool has_service(const std::string& section) const;
  /// Every registered service section, sorted.
  std::vector<std::string> service_names() const;
  /// Makes the service for `section` (kept alive with its plugin library).
  std::shared_ptr<Service> make_service(const ServiceSection& section) const;

  /// Loads every plugin file (*.so) in `dirs` (default: the standard search
  /// path), in name order per directory, skipping what is already loaded.
  /// A file that fails to load does not stop the others: its message is
  /// returned, one per failure.
  std::vector<std::string> load_all(const std::vector<std::filesystem::path>& dirs);

  /// True if a loaded plugin provides the subcommand `name`.
  bool has_command(const std::string& name) const;
  /// Every registered subcommand, sorted, with its one-line doc.
  std::vector<std::pair<std::string, std::string>> commands() const;
  /// Runs the subcommand `name` (see CommandType::main). What it throws is
  /// rethrown as a ConfigError owned by the runtime, carrying the message.
  int run_command(const std::string& name, const std::vector<std::string>& args, std::ostream& out,
                  std::ostream& err) const;

  /// Plugins loaded so far, in load order.
  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

 private:
  struct Entry {
    ComponentType type;
    std::string provider;
  };
  struct Library;  // a loaded shared library (Boost.DLL), kept alive by the types made from it

  struct ServiceEntry {
    ServiceType type;
    std::string provider;
  };
  std::map<std::string, Entry> types_;
  std::map<std::string, ServiceEntry> services_;
  std::map<std::string, CommandType> commands_;
  std::vector<LoadedPlugin> plugins_;
  std::vector<std::shared_ptr<Library>> libraries_;
};

}  // namespace ganglion
