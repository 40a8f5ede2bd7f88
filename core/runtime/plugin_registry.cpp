#include "runtime/plugin_registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "runtime/errors.hpp"
#include "runtime/recording_service.hpp"
#include "runtime/text.hpp"

namespace ganglion {

namespace fs = std::filesystem;

struct PluginRegistry::Library {
  boost::dll::shared_library library;
};

PluginRegistry::PluginRegistry() {
  add_service(recording_service_type(), "the runtime");
}
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::default_search_path() const {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("GANGLION_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string dir;
    while (std::getline(s, dir, ':')) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  // The standard plugins live next to this runtime library, in the build
  // tree (build/lib) as in an install (<prefix>/<libdir>).
  boost::dll::fs::error_code ec;
  const auto self = boost::dll::this_line_location(ec);
  if (!ec) dirs.push_back(fs::path(self.parent_path().string()) / "ganglion" / "plugins");
  return dirs;
}

fs::path PluginRegistry::find(const std::string& name, const std::vector<fs::path>& extra) const {
  const fs::path given(name);
  if (given.has_parent_path() || given.extension() == ".so") {
    if (fs::is_regular_file(given)) return fs::absolute(given);
    if (given.is_absolute() || given.has_parent_path()) {
      throw ConfigError("plugin '" + name + "': file not found");
    }
  }
  std::vector<fs::path> dirs = extra;
  for (auto& d : default_search_path()) dirs.push_back(d);
  const std::string candidates[] = {"lib" + name + ".so", name + ".so", name};
  for (const fs::path& dir : dirs) {
    for (const std::string& file : candidates) {
      std::error_code ec;
      const fs::path p = dir / file;
      if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec);
    }
  }
  std::string searched;
  std::vector<std::string> available;  // the plugin names on the search path, for a suggestion
  for (const fs::path& dir : dirs) {
    searched += "\n  " + dir.lexically_normal().string();
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() != ".so") continue;
      std::string stem = entry.path().stem().string();
      if (stem.rfind("lib", 0) == 0) stem.erase(0, 3);
      available.push_back(stem);
    }
  }
  throw ConfigError("plugin '" + name + "': not found" + did_you_mean(name, available) +
                    " (looked for lib" + name + ".so, " + name + ".so, " + name +
                    ") in:" + searched +
                    "\nset GANGLION_PLUGIN_PATH or the config's plugin_path to its directory");
}

const LoadedPlugin& PluginRegistry::load(const fs::path& path) {
  std::error_code fec;
  const fs::path canonical = fs::weakly_canonical(path, fec);
  for (const LoadedPlugin& p : plugins_) {
    if (p.path == canonical) return p;
  }
  const std::string where = "plugin '" + canonical.string() + "'";
  if (!fs::is_regular_file(canonical)) throw ConfigError(where + ": file not found");

  auto lib = std::make_shared<Library>();
  boost::dll::fs::error_code ec;
  dlerror();  // clear any stale message
  lib->library.load(canonical.string(), boost::dll::load_mode::rtld_now, ec);
  if (ec || !lib->library.is_loaded()) {
    // Report the dynamic loader's own text, not the errno Boost attaches.
    const char* text = dlerror();
    throw ConfigError(
        where + ": cannot be loaded: " + (text != nullptr ? std::string(text) : ec.message()));
  }
  if (!lib->library.has(kPluginEntryPoint)) {
    throw ConfigError(where + ": not a ganglion plugin: it exports no '" +
                      std::string(kPluginEntryPoint) +
                      "' entry point (build it with ganglion_add_plugin() and GANGLION_PLUGIN())");
  }
  PluginDescriptor descriptor;
  try {
    descriptor = lib->library.get_alias<PluginEntryPoint>(kPluginEntryPoint)();
  } catch (const std::exception& e) {
    throw ConfigError(where + ": its entry point threw: " + e.what());
  }
  if (descriptor.abi_version != kRuntimeAbiVersion) {
    throw ConfigError(where + " ('" + descriptor.name + "' " + descriptor.version +
                      "): built against runtime ABI version " +
                      std::to_string(descriptor.abi_version) + ", this runtime has ABI version " +
                      std::to_string(kRuntimeAbiVersion) + "; rebuild the plugin against it");
  }
  const std::string provider = "'" + descriptor.name + "' (" + canonical.string() + ")";
  for (const ComponentType& t : descriptor.types) {
    const auto it = types_.find(t.name);
    if (it != types_.end()) {
      throw ConfigError("component type '" + t.name + "' is provided by both " +
                        it->second.provider + " and " + provider);
    }
  }
  for (const ServiceType& s : descriptor.services) {
    const auto it = services_.find(s.section);
    if (it != services_.end()) {
      throw ConfigError("service '" + s.section + "' is provided by both " + it->second.provider +
                        " and " + provider);
    }
  }
  for (const CommandType& c : descriptor.commands) {
    if (commands_.count(c.name) != 0) {
      throw ConfigError("command '" + c.name + "' is provided by two plugins, the second " +
                        provider);
    }
  }
  LoadedPlugin record{descriptor.name, descriptor.version, canonical, {}, {}, {}};
  std::shared_ptr<const void> keep(lib, &lib->library);
  for (ComponentType& t : descriptor.types) {
    record.types.push_back(t.name);
    t.library = keep;
    const std::string type_name = t.name;
    types_.emplace(type_name, Entry{std::move(t), provider});
  }
  for (ServiceType& s : descriptor.services) {
    record.services.push_back(s.section);
    s.library = keep;
    const std::string section = s.section;
    services_.emplace(section, ServiceEntry{std::move(s), provider});
  }
  for (CommandType& c : descriptor.commands) {
    record.commands.push_back(c.name);
    c.library = keep;
    const std::string name = c.name;
    commands_.emplace(name, std::move(c));
  }
  libraries_.push_back(std::move(lib));
  plugins_.push_back(std::move(record));
  return plugins_.back();
}

void PluginRegistry::add(ComponentType type, const std::string& provider) {
  const auto it = types_.find(type.name);
  if (it != types_.end()) {
    throw ConfigError("component type '" + type.name + "' is provided by both " +
                      it->second.provider + " and " + provider);
  }
  const std::string name = type.name;
  types_.emplace(name, Entry{std::move(type), provider});
}

bool PluginRegistry::has(const std::string& name) const {
  return types_.count(name) != 0;
}

std::vector<std::string> PluginRegistry::type_names() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : types_) names.push_back(name);
  return names;
}

const ComponentType& PluginRegistry::type(const std::string& name) const {
  const auto it = types_.find(name);
  if (it != types_.end()) return it->second.type;
  throw ConfigError("unknown component type '" + name + "'" + did_you_mean(name, type_names()) +
                    "; " + std::to_string(types_.size()) +
                    " types are registered (see 'ganglion list')");
}

void PluginRegistry::add_service(ServiceType type, const std::string& provider) {
  const auto it = services_.find(type.section);
  if (it != services_.end()) {
    throw ConfigError("service '" + type.section + "' is provided by both " + it->second.provider +
                      " and " + provider);
  }
  const std::string section = type.section;
  services_.emplace(section, ServiceEntry{std::move(type), provider});
}

bool PluginRegistry::has_service(const std::string& section) const {
  return services_.count(section) != 0;
}

std::vector<std::string> PluginRegistry::service_names() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : services_) names.push_back(name);
  return names;
}

const ServiceType& PluginRegistry::service(const std::string& section) const {
  const auto it = services_.find(section);
  if (it != services_.end()) return it->second.type;
  throw ConfigError("no loaded plugin provides a service for section '" + section + "'" +
                    did_you_mean(section, service_names()));
}

namespace {

/// A plugin's service behind the runtime's own: what its methods throw is
/// rethrown as the runtime's error (rethrow_owned), and the plugin library is
/// held until the service is destroyed.
class GuardedService final : public Service {
 public:
  GuardedService(std::unique_ptr<Service> inner, std::shared_ptr<const void> library,
                 std::string section)
      : library_(std::move(library)), inner_(std::move(inner)), section_(std::move(section)) {}

  void attach(Graph& graph) override {
    try {
      inner_->attach(graph);
    } catch (...) {
      rethrow_owned("");
    }
  }
  void start(const RunView& run) override {
    try {
      inner_->start(run);
    } catch (...) {
      rethrow_owned("service '" + section_ + "': start failed: ");
    }
  }
  void poll() override {
    try {
      inner_->poll();
    } catch (...) {
      rethrow_owned("service '" + section_ + "': ");
    }
  }
  void stop() noexcept override { inner_->stop(); }
  Service* target() override { return inner_->target(); }
  std::vector<std::string> report() const override {
    try {
      return inner_->report();
    } catch (...) {
      rethrow_owned("service '" + section_ + "': ");
    }
  }

 private:
  std::shared_ptr<const void> library_;  // declared first: released last
  std::unique_ptr<Service> inner_;
  std::string section_;
};

}  // namespace

std::shared_ptr<Service> PluginRegistry::make_service(const ServiceSection& section) const {
  const ServiceType& type = service(section.name);
  std::unique_ptr<Service> made;
  try {
    made = type.make(section);
  } catch (...) {
    rethrow_owned("");
  }
  if (!made) throw ConfigError("service '" + section.name + "': its factory returned nothing");
  return std::make_shared<GuardedService>(std::move(made), type.library, section.name);
}

std::vector<std::string> PluginRegistry::load_all(const std::vector<fs::path>& dirs) {
  std::vector<std::string> failures;
  for (const fs::path& dir : dirs.empty() ? default_search_path() : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".so") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      try {
        load(f);
      } catch (const ConfigError& e) {
        failures.emplace_back(e.what());
      }
    }
  }
  return failures;
}

bool PluginRegistry::has_command(const std::string& name) const {
  return commands_.count(name) != 0;
}

std::vector<std::pair<std::string, std::string>> PluginRegistry::commands() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, c] : commands_) out.emplace_back(name, c.doc);
  return out;
}

int PluginRegistry::run_command(const std::string& name, const std::vector<std::string>& args,
                                std::ostream& out, std::ostream& err) const {
  const auto it = commands_.find(name);
  if (it == commands_.end())
    throw ConfigError("no loaded plugin provides the command '" + name + "'");
  // The exception object and its message may live in the plugin's code and
  // data: copy the message into a runtime-owned error while both exist.
  std::string message;
  try {
    return it->second.main(args, out, err);
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "the command threw an exception that is not a std::exception";
  }
  throw ConfigError(message);
}

}  // namespace ganglion
