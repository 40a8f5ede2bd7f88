#include "runtime/graph_builder.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "runtime/component_type.hpp"
#include "runtime/errors.hpp"
#include "runtime/graph_loader.hpp"
#include "runtime/rate_group.hpp"
#include "runtime/text.hpp"

namespace ganglion {

namespace {

[[noreturn]] void fail_at(const SourceLocation& where, const std::string& message) {
  throw ConfigError(where.str() + ": " + message);
}

bool parse_real(const std::string& text, double& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(out);
}

bool parse_integer(const std::string& text, std::int64_t& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string as_written(const RawParam& raw) {
  if (!raw.is_list) return "'" + raw.scalar + "'";
  std::string s = "[";
  for (std::size_t i = 0; i < raw.list.size(); ++i) s += (i ? ", " : "") + raw.list[i];
  return s + "]";
}

}  // namespace

ParamValue convert_param(const RawParam& raw, const ParamSpec& spec, const std::string& owner) {
  const std::string head = owner + ": parameter '" + spec.name + "' must be ";
  const std::string found = ", found " + as_written(raw);
  ParamValue value;
  if (spec.type == ParamType::kRealVector) {
    if (!raw.is_list) fail_at(raw.where, head + "a list of numbers" + found);
    std::vector<double> v;
    for (const auto& item : raw.list) {
      double x = 0;
      if (!parse_real(item, x)) fail_at(raw.where, head + "a list of numbers" + found);
      v.push_back(x);
    }
    value = std::move(v);
  } else if (spec.type == ParamType::kStringVector) {
    if (!raw.is_list) fail_at(raw.where, head + "a list of strings" + found);
    value = raw.list;
  } else {
    if (raw.is_list) fail_at(raw.where, head + "a single " + to_string(spec.type) + found);
    switch (spec.type) {
      case ParamType::kBoolean:
        if (raw.scalar != "true" && raw.scalar != "false") {
          fail_at(raw.where, head + "true or false" + found);
        }
        value = raw.scalar == "true";
        break;
      case ParamType::kInteger: {
        std::int64_t i = 0;
        if (!parse_integer(raw.scalar, i)) fail_at(raw.where, head + "an integer" + found);
        value = i;
        break;
      }
      case ParamType::kReal: {
        double x = 0;
        if (!parse_real(raw.scalar, x)) fail_at(raw.where, head + "a number" + found);
        value = x;
        break;
      }
      case ParamType::kString:
        value = raw.scalar;
        break;
      case ParamType::kPath: {
        // Relative to the config file that wrote it; --set values to the working directory.
        std::filesystem::path p(raw.scalar);
        if (p.is_relative() && raw.where.line > 0) {
          p = std::filesystem::path(raw.where.file).parent_path() / p;
        }
        value = p.lexically_normal().string();
        break;
      }
      case ParamType::kRealVector:
      case ParamType::kStringVector:
        break;  // handled above
    }
  }
  try {
    check_param(spec, value, owner);
  } catch (const ConfigError& e) {
    fail_at(raw.where, e.what());
  }
  return value;
}

std::unique_ptr<Graph> build_unfinalized_graph(const GraphSpec& spec, PluginRegistry& registry) {
  const std::string top = spec.file.string();
  for (std::size_t i = 0; i < spec.plugins.size(); ++i) {
    try {
      registry.load(registry.find(spec.plugins[i], spec.plugin_path));
    } catch (const ConfigError& e) {
      const std::string where =
          i < spec.plugin_locations.size() ? spec.plugin_locations[i].str() : top;
      throw ConfigError(where + ": " + e.what());
    }
  }

  auto graph = std::make_unique<Graph>();
  for (const RateGroupSpec& t : spec.threads) graph->add_group(t);

  for (const ComponentSpec& c : spec.components) {
    const std::string owner = "component '" + c.name + "' (" + c.type + ")";
    const ComponentType* type = nullptr;
    try {
      type = &registry.type(c.type);
    } catch (const ConfigError& e) {
      fail_at(c.where, "component '" + c.name + "': " + e.what());
    }
    Params given;
    for (const auto& [name, raw] : c.params) {
      const ParamSpec* ps = nullptr;
      std::vector<std::string> declared;
      for (const ParamSpec& s : type->params) {
        declared.push_back(s.name);
        if (s.name == name) ps = &s;
      }
      if (ps == nullptr) {
        std::string list;
        for (const auto& d : declared) list += (list.empty() ? "" : ", ") + d;
        fail_at(raw.where, owner + ": unknown parameter '" + name + "'" +
                               did_you_mean(name, declared) +
                               "; its parameters are: " + (list.empty() ? "none" : list));
      }
      given.set(name, convert_param(raw, *ps, owner));
    }
    try {
      instantiate(*graph, *type, c.name, c.thread, given);
    } catch (const ConfigError& e) {
      fail_at(c.where, e.what());
    }
  }

  for (const ConnectionSpec& c : spec.connections) {
    try {
      graph->connect(c.from, c.to, c.options);
    } catch (const ConfigError& e) {
      fail_at(c.where, e.what());
    }
  }

  // Services last: their taps and feeds name the ports made above.
  for (std::shared_ptr<Service>& service : make_services(spec, registry)) {
    service->attach(*graph);  // errors carry the section's file:line:column
    graph->add_service(std::move(service));
  }
  return graph;
}

SourceLocation locate(const GraphSpec& spec, const GraphError& e) {
  const auto& names = e.components();
  if (names.size() >= 2) {
    // A cycle: the connection from its first component to its second.
    for (const ConnectionSpec& c : spec.connections) {
      if (c.from.rfind(names[0] + ".", 0) == 0 && c.from.size() > names[0].size() &&
          c.from.find('.', names[0].size() + 1) == std::string::npos &&
          c.to.rfind(names[1] + ".", 0) == 0) {
        return c.where;
      }
    }
  }
  if (!names.empty()) {
    for (const ComponentSpec& c : spec.components) {
      if (c.name == names[0]) return c.where;
    }
  }
  return SourceLocation{spec.file.string(), 0, 0};
}

void check_activation(const GraphSpec& spec, Graph& graph) {
  auto where = [&](const Component& c) {
    for (const ComponentSpec& cs : spec.components) {  // only on an error: a scan is fine
      if (cs.name == c.name()) return cs.where;
    }
    return SourceLocation{spec.file.string(), 0, 0};
  };
  for (ScheduledGroup& g : graph.groups()) {
    for (Component* c : g.order) {
      try {
        c->activate();
      } catch (const ConfigError& e) {
        const std::string message = where(*c).str() + ": " + e.what();
        (void)deactivate_all(graph);
        throw ConfigError(message);
      }
    }
  }
  const std::string failed = deactivate_all(graph);
  if (!failed.empty()) throw ConfigError(spec.file.string() + ": " + failed);
}

std::unique_ptr<Graph> build_graph(const GraphSpec& spec, PluginRegistry& registry) {
  auto graph = build_unfinalized_graph(spec, registry);
  try {
    graph->finalize();
  } catch (const GraphError& e) {
    fail_at(locate(spec, e), e.what());
  }
  return graph;
}

std::vector<std::shared_ptr<Service>> make_services(const GraphSpec& spec,
                                                    const PluginRegistry& registry) {
  std::vector<std::shared_ptr<Service>> services;
  for (const SectionSpec& section : spec.sections) {
    if (!registry.has_service(section.name)) {
      std::vector<std::string> known = graph_top_level_keys();
      const std::vector<std::string> sections = registry.service_names();
      known.insert(known.end(), sections.begin(), sections.end());
      std::string graph_keys, section_keys;
      for (const auto& k : graph_top_level_keys())
        graph_keys += (graph_keys.empty() ? "" : ", ") + k;
      for (const auto& k : sections) section_keys += (section_keys.empty() ? "" : ", ") + k;
      fail_at(section.where, "unknown key '" + section.name + "' in the top level" +
                                 did_you_mean(section.name, known) + "; expected one of: " +
                                 graph_keys + ", or a section of a loaded plugin's service (" +
                                 (section_keys.empty() ? "none" : section_keys) + ")");
    }
    ServiceSection s{section.name, section.where.file, section.node.get(),
                     std::filesystem::path(section.where.file).parent_path().string()};
    try {
      services.push_back(registry.make_service(s));
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      // Errors that already carry a location keep it; others get the section's.
      if (what.rfind(section.where.file + ":", 0) == 0) throw;
      fail_at(section.where, "section '" + section.name + "': " + what);
    }
  }
  return services;
}

}  // namespace ganglion
