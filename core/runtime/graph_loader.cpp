#include "runtime/graph_loader.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_set>

#include "runtime/errors.hpp"
#include "runtime/text.hpp"
#include "runtime/yaml_reader.hpp"

namespace ganglion {

namespace fs = std::filesystem;
using yaml::fail;
using yaml::location;
using yaml::StrictMap;

std::string SourceLocation::str() const {
  if (line == 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ConnectionOptions parse_connection_policy(const std::string& text) {
  ConnectionOptions o;
  if (text == "latest") return o;
  if (text == "delay(1)" || text == "delay") {
    o.policy = ConnectionPolicy::kDelay;
    return o;
  }
  if (text.rfind("queue(", 0) == 0 && text.back() == ')') {
    const std::string n = text.substr(6, text.size() - 7);
    std::size_t used = 0;
    long long cap = -1;
    try {
      cap = std::stoll(n, &used);
    } catch (...) {
    }
    if (used == n.size() && cap >= 1 && cap <= (1 << 24)) {
      o.policy = ConnectionPolicy::kQueue;
      o.capacity = static_cast<std::size_t>(cap);
      return o;
    }
    throw ConfigError("queue capacity must be an integer in [1, 16777216], found '" + n + "'");
  }
  throw ConfigError("unknown connection policy '" + text +
                    "'; expected latest, queue(N) or delay(1)");
}

std::string to_string(const ConnectionOptions& o) {
  switch (o.policy) {
    case ConnectionPolicy::kLatest:
      return "latest";
    case ConnectionPolicy::kQueue:
      return "queue(" + std::to_string(o.capacity) + ")";
    case ConnectionPolicy::kDelay:
      return "delay(1)";
  }
  return "?";
}

namespace {

const std::vector<std::string> kTopKeys = {"ganglion", "plugins",    "plugin_path",
                                           "threads",  "components", "connections"};
const std::vector<std::string> kIncludeKeys = {"ganglion", "plugins", "components", "connections",
                                               "expose"};
const std::vector<std::string> kBodyKeys = {"components", "connections", "expose"};
const std::vector<std::string> kThreadKeys = {"rate_hz", "priority", "cpu"};
/// Deeper include chains are refused (with a message) long before the stack could overflow.
constexpr std::size_t kMaxIncludeDepth = 64;
const std::vector<std::string> kEntryKeys = {"type",      "thread",  "params",
                                             "composite", "include", "set"};
const std::vector<std::string> kConnectionKeys = {"from", "to", "policy"};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

/// Keys of a mapping whose keys are names (components, params, threads):
/// each must be a scalar and appear once.
std::vector<std::pair<std::string, YAML::Node>> named_entries(const YAML::Node& node,
                                                              const std::string& file,
                                                              const std::string& what) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  if (!node || node.IsNull()) return out;
  if (!node.IsMap()) fail(location(file, node), what + " must be a mapping of names");
  std::unordered_set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = yaml::scalar(it->first, file, "a name");
    if (!seen.insert(key).second) {
      fail(location(file, it->first), "duplicate key '" + key + "' in " + what);
    }
    out.emplace_back(key, it->second);
  }
  return out;
}

RawParam raw_param(const YAML::Node& node, const SourceLocation& where, const std::string& file,
                   const std::string& what) {
  RawParam p;
  p.where = where;
  if (node.IsScalar()) {
    p.scalar = node.Scalar();
  } else if (node.IsSequence()) {
    p.is_list = true;
    for (const auto& item : node) p.list.push_back(yaml::scalar(item, file, "values in " + what));
  } else {
    fail(location(file, node), what + " must be a value or a list of values");
  }
  return p;
}

void check_name(const std::string& name, const SourceLocation& where, const std::string& what) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (!ok) {
    fail(where, what + " name '" + name +
                    "' may contain only letters, digits, '_' and '-' (dots separate scopes)");
  }
}

class Loader {
 public:
  explicit Loader(GraphSpec& spec) : spec_(spec) {}

  void load_top(const fs::path& file) {
    const std::string f = file.string();
    const YAML::Node root = yaml::load_file(f);
    if (!root || root.IsNull()) fail(SourceLocation{f, 1, 1}, "the config is empty");
    // Keys other than the graph's own are service sections, checked
    // against the services of the loaded plugins by the builder.
    std::vector<std::string> top_keys = kTopKeys;
    if (root.IsMap()) {
      for (auto it = root.begin(); it != root.end(); ++it) {
        if (!it->first.IsScalar()) continue;
        const std::string key = it->first.Scalar();
        if (std::find(top_keys.begin(), top_keys.end(), key) != top_keys.end()) continue;
        top_keys.push_back(key);
        spec_.sections.push_back(SectionSpec{key, std::make_shared<const YAML::Node>(it->second),
                                             location(f, it->first)});
      }
    }
    const StrictMap top(root, f, "the top level", top_keys);
    read_version(top, f);
    include_stack_.push_back(canonical_path(file, SourceLocation{f, 0, 0}));
    read_plugins(top, file);
    if (top.has("plugin_path")) {
      for (const auto& d : sequence(top.get("plugin_path"), f, "plugin_path")) {
        spec_.plugin_path.push_back(
            canonical_path(file.parent_path() / yaml::scalar(d, f, "a directory"), location(f, d)));
      }
    }
    read_threads(top, f);
    Scope scope;
    read_body(top, file, "", std::nullopt, scope);
    include_stack_.pop_back();
  }

 private:
  // fs::weakly_canonical without its exception: a path the file system
  // refuses (a name too long, a loop of links) is a config error at `where`.
  static fs::path canonical_path(const fs::path& path, const SourceLocation& where) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    if (ec) fail(where, "path '" + path.string() + "': " + ec.message());
    return canonical;
  }

  // What a name means inside one composite body.
  struct Local {
    bool composite = false;
    std::string scoped;                          // leaf: scoped component name
    std::map<std::string, std::string> exposed;  // composite: port -> leaf endpoint
  };
  using Scope = std::map<std::string, Local>;

  static std::vector<YAML::Node> sequence(const YAML::Node& node, const std::string& file,
                                          const std::string& what) {
    if (!node.IsSequence()) fail(location(file, node), "'" + what + "' must be a list");
    return std::vector<YAML::Node>(node.begin(), node.end());
  }

  void read_version(const StrictMap& m, const std::string& file) {
    if (!m.has("ganglion")) {
      fail(m.where(), "missing 'ganglion: 1' (the schema version) at the top of the config");
    }
    const auto v = m.integer("ganglion");
    if (v != 1) {
      fail(location(file, m.get("ganglion")),
           "schema version " + std::to_string(v) + " is not supported; this ganglion reads 1");
    }
  }

  void read_plugins(const StrictMap& m, const fs::path& file) {
    if (!m.has("plugins")) return;
    const std::string f = file.string();
    for (const auto& p : sequence(m.get("plugins"), f, "plugins")) {
      std::string name = yaml::scalar(p, f, "a plugin name or path");
      // A path (it has a '/') is relative to the config that names it.
      if (name.find('/') != std::string::npos && fs::path(name).is_relative()) {
        name = (file.parent_path() / name).lexically_normal().string();
      }
      if (std::find(spec_.plugins.begin(), spec_.plugins.end(), name) == spec_.plugins.end()) {
        spec_.plugins.push_back(name);
        spec_.plugin_locations.push_back(location(f, p));
      }
    }
  }

  void read_threads(const StrictMap& top, const std::string& file) {
    if (!top.has("threads")) fail(top.where(), "the config needs a 'threads' section");
    for (const auto& [name, node] : named_entries(top.get("threads"), file, "threads")) {
      check_name(name, location(file, node), "thread");
      const StrictMap t(node, file, "thread '" + name + "'", kThreadKeys);
      RateGroupSpec g;
      g.name = name;
      g.rate_hz = t.real("rate_hz");
      if (!(g.rate_hz >= kMinRateHz && g.rate_hz <= kMaxRateHz)) {
        fail(location(file, t.get("rate_hz")),
             "thread '" + name +
                 "': rate_hz must be in [0.001, 1e6] (a period of at most 1000 s), "
                 "found " +
                 t.string("rate_hz"));
      }
      if (t.has("priority")) {
        g.priority = static_cast<int>(t.integer("priority"));
        if (g.priority < 0 || g.priority > 99) {
          fail(location(file, t.get("priority")), "thread '" + name +
                                                      "': priority must be in [0, 99], found " +
                                                      std::to_string(g.priority));
        }
      }
      if (t.has("cpu")) {
        g.cpu = static_cast<int>(t.integer("cpu"));
        if (g.cpu < -1 || g.cpu > 1023) {
          fail(location(file, t.get("cpu")), "thread '" + name +
                                                 "': cpu must be -1 (any) or a CPU number, found " +
                                                 std::to_string(g.cpu));
        }
      }
      spec_.threads.push_back(g);
    }
    if (spec_.threads.empty())
      fail(top.where("threads"), "'threads' must define at least one thread");
  }

  std::string thread_for(const std::string& given, const std::optional<std::string>& inherited,
                         const SourceLocation& where, const std::string& component) {
    std::string t = !given.empty() ? given : inherited.value_or("");
    if (t.empty()) {
      if (spec_.threads.size() == 1) return spec_.threads.front().name;
      fail(where, "component '" + component +
                      "' has no 'thread' (and no enclosing composite "
                      "gives one); there are " +
                      std::to_string(spec_.threads.size()) + " threads");
    }
    std::vector<std::string> names;
    for (const auto& g : spec_.threads) names.push_back(g.name);
    if (std::find(names.begin(), names.end(), t) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      fail(where, "component '" + component + "': unknown thread '" + t + "'" +
                      did_you_mean(t, names) + "; threads are: " + list);
    }
    return t;
  }

  // Reads components, connections and expose of one body into `scope`;
  // returns the exposed ports (port -> leaf endpoint).
  std::map<std::string, std::string> read_body(const StrictMap& body, const fs::path& file,
                                               const std::string& prefix,
                                               const std::optional<std::string>& thread,
                                               Scope& scope) {
    const std::string f = file.string();
    for (const auto& [name, node] : named_entries(body.get("components"), f, "components")) {
      const SourceLocation where = location(f, node);
      check_name(name, where, "component");
      const std::string scoped = prefix + name;
      const StrictMap e(node, f, "component '" + scoped + "'", kEntryKeys);
      const int kinds = e.has("type") + e.has("composite") + e.has("include");
      if (kinds != 1) {
        fail(where, "component '" + scoped +
                        "' needs exactly one of 'type' (a component), "
                        "'composite' (an inline subgraph) or 'include' (a "
                        "subgraph file), found " +
                        std::to_string(kinds));
      }
      const std::string given_thread = e.has("thread") ? e.string("thread") : "";
      if (e.has("type")) {
        if (e.has("set")) fail(e.where("set"), "'set' belongs to composites; use 'params' here");
        ComponentSpec c;
        c.name = scoped;
        c.type = e.string("type");
        c.where = where;
        c.thread = thread_for(given_thread, thread, where, scoped);
        c.scope = scope_path(prefix);
        for (const auto& [pname, pnode] :
             named_entries(e.get("params"), f, "params of '" + scoped + "'")) {
          c.params[pname] = raw_param(pnode, location(f, pnode), f, "parameter '" + pname + "'");
        }
        spec_.components.push_back(std::move(c));
        scope[name] = Local{false, scoped, {}};
        continue;
      }
      if (e.has("params")) fail(e.where("params"), "composites take 'set', not 'params'");
      const std::optional<std::string> inner_thread =
          given_thread.empty()
              ? thread
              : std::optional<std::string>(thread_for(given_thread, thread, where, scoped));
      Scope inner;
      std::map<std::string, std::string> exposed;
      spec_.composites.push_back(CompositeSpec{scoped, f, where});
      if (e.has("composite")) {
        const StrictMap b(e.get("composite"), f, "composite '" + scoped + "'", kBodyKeys);
        exposed = read_body(b, file, scoped + ".", inner_thread, inner);
      } else {
        exposed = read_include(e, file, scoped, inner_thread, inner);
      }
      if (e.has("set")) {
        for (const auto& [key, vnode] : named_entries(e.get("set"), f, "set of '" + scoped + "'")) {
          apply(scoped + "." + key, raw_param(vnode, location(f, vnode), f, "'" + key + "'"),
                location(f, vnode));
        }
      }
      scope[name] = Local{true, scoped, std::move(exposed)};
    }

    if (body.has("connections")) {
      for (const auto& c : sequence(body.get("connections"), f, "connections")) {
        read_connection(c, f, scope);
      }
    }

    std::map<std::string, std::string> exposed;
    if (body.has("expose")) {
      for (const auto& [port, node] : named_entries(body.get("expose"), f, "expose")) {
        check_name(port, location(f, node), "exposed port");
        const std::string inner = yaml::scalar(node, f, "an inner port 'component.port'");
        exposed[port] = resolve(inner, scope, location(f, node), "expose '" + port + "'");
      }
    }
    return exposed;
  }

  static std::vector<std::string> scope_path(const std::string& prefix) {
    std::vector<std::string> parts;
    std::string cur;
    for (char ch : prefix) {
      if (ch == '.') {
        parts.push_back(cur);
        cur.clear();
      } else {
        cur += ch;
      }
    }
    return parts;
  }

  std::map<std::string, std::string> read_include(const StrictMap& e, const fs::path& file,
                                                  const std::string& scoped,
                                                  const std::optional<std::string>& thread,
                                                  Scope& inner) {
    const std::string f = file.string();
    const YAML::Node inc = e.get("include");
    const std::string rel = yaml::scalar(inc, f, "a file name");
    const fs::path path = (file.parent_path() / rel).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      fail(location(f, inc),
           "include '" + rel + "': no such file (looked for " + path.string() + ")");
    }
    const fs::path canonical = canonical_path(path, location(f, inc));
    if (include_stack_.size() >= kMaxIncludeDepth) {
      fail(location(f, inc), "include '" + rel + "': includes nest deeper than " +
                                 std::to_string(kMaxIncludeDepth) + " files");
    }
    const auto again = std::find(include_stack_.begin(), include_stack_.end(), canonical);
    if (again != include_stack_.end()) {
      std::string chain;
      for (auto it = again; it != include_stack_.end(); ++it)
        chain += it->filename().string() + " -> ";
      fail(location(f, inc), "include cycle: " + chain + canonical.filename().string());
    }
    const std::string pf = path.string();
    const YAML::Node root = yaml::load_file(pf);
    const StrictMap body(root, pf, "included graph '" + rel + "'", kIncludeKeys);
    if (body.has("ganglion")) read_version(body, pf);
    read_plugins(body, path);
    include_stack_.push_back(canonical);
    auto exposed = read_body(body, path, scoped + ".", thread, inner);
    include_stack_.pop_back();
    return exposed;
  }

  // Resolves "local.port" within a scope to a leaf endpoint "scoped.port".
  std::string resolve(const std::string& endpoint, const Scope& scope, const SourceLocation& where,
                      const std::string& what) {
    const auto dot = endpoint.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == endpoint.size()) {
      fail(where, what + ": '" + endpoint + "' must be 'component.port'");
    }
    const std::string local = endpoint.substr(0, dot);
    const std::string port = endpoint.substr(dot + 1);
    const auto it = scope.find(local);
    if (it == scope.end()) {
      std::vector<std::string> names;
      for (const auto& [n, l] : scope) names.push_back(n);
      fail(where, what + ": no component '" + local + "' here" + did_you_mean(local, names));
    }
    if (!it->second.composite) return it->second.scoped + "." + port;
    const auto ex = it->second.exposed.find(port);
    if (ex == it->second.exposed.end()) {
      std::vector<std::string> ports;
      std::string list;
      for (const auto& [p, target] : it->second.exposed) {
        ports.push_back(p);
        list += (list.empty() ? "" : ", ") + p;
      }
      fail(where, what + ": composite '" + it->second.scoped + "' exposes no port '" + port + "'" +
                      did_you_mean(port, ports) +
                      "; it exposes: " + (list.empty() ? "none" : list));
    }
    return ex->second;
  }

  void read_connection(const YAML::Node& node, const std::string& f, const Scope& scope) {
    const SourceLocation where = location(f, node);
    std::string from, to, policy = "latest";
    if (node.IsScalar()) {
      // "a.out -> b.in" or "a.out -> b.in [queue(8)]"
      std::string text = trim(node.Scalar());
      const auto bracket = text.find('[');
      if (bracket != std::string::npos) {
        if (text.back() != ']') {
          fail(where, "connection '" + node.Scalar() +
                          "': the policy goes in brackets at the end, "
                          "e.g. 'a.out -> b.in [queue(8)]'");
        }
        policy = trim(text.substr(bracket + 1, text.size() - bracket - 2));
        text = text.substr(0, bracket);
      }
      const auto arrow = text.find("->");
      if (arrow == std::string::npos) {
        fail(where, "connection '" + node.Scalar() +
                        "' must read 'component.port -> component.port' (optionally '[policy]')");
      }
      from = trim(text.substr(0, arrow));
      to = trim(text.substr(arrow + 2));
    } else {
      const StrictMap m(node, f, "a connection", kConnectionKeys);
      from = m.string("from");
      to = m.string("to");
      if (m.has("policy")) policy = m.string("policy");
    }
    ConnectionSpec c;
    try {
      c.options = parse_connection_policy(policy);
    } catch (const ConfigError& e) {
      fail(where, std::string("connection '") + from + " -> " + to + "': " + e.what());
    }
    const std::string what = "connection '" + from + " -> " + to + "'";
    c.from = resolve(from, scope, where, what);
    c.to = resolve(to, scope, where, what);
    c.where = where;
    spec_.connections.push_back(std::move(c));
  }

 public:
  // Sets parameter `key` ("scoped.component.param") to `value`.
  void apply(const std::string& key, RawParam value, const SourceLocation& where) {
    const auto dot = key.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) {
      fail(where, "override '" + key + "' must be 'component.param'");
    }
    const std::string component = key.substr(0, dot);
    const std::string param = key.substr(dot + 1);
    std::vector<std::string> names;
    for (ComponentSpec& c : spec_.components) {
      if (c.name == component) {
        c.params[param] = std::move(value);
        return;
      }
      names.push_back(c.name);
    }
    fail(where, "override '" + key + "': no component '" + component + "'" +
                    did_you_mean(component, names));
  }

 private:
  GraphSpec& spec_;
  std::vector<fs::path> include_stack_;
};

}  // namespace

void apply_override(GraphSpec& spec, const std::string& assignment) {
  const SourceLocation where{"--set " + assignment, 0, 0};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail(where, "expected component.param=value");
  }
  const std::string key = trim(assignment.substr(0, eq));
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    fail(where, "value '" + text + "' is not valid YAML: " + e.msg);
  }
  if (!value || value.IsNull()) fail(where, "no value after '='");
  RawParam raw;
  raw.where = where;
  if (value.IsScalar()) {
    raw.scalar = value.Scalar();
  } else if (value.IsSequence()) {
    raw.is_list = true;
    for (const auto& item : value) {
      if (!item.IsScalar()) fail(where, "a list value must hold plain values");
      raw.list.push_back(item.Scalar());
    }
  } else {
    fail(where, "value must be a scalar or a list");
  }
  Loader(spec).apply(key, std::move(raw), where);
}

GraphSpec load_graph_spec(const fs::path& file, const std::vector<std::string>& overrides) {
  GraphSpec spec;
  spec.file = file;
  std::error_code ec;
  if (!fs::exists(file, ec)) throw ConfigError(file.string() + ": no such file");
  Loader(spec).load_top(file);
  for (const auto& o : overrides) apply_override(spec, o);
  return spec;
}

const std::vector<std::string>& graph_top_level_keys() {
  return kTopKeys;
}

}  // namespace ganglion
