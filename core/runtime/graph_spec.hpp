#pragma once
/// @file graph_spec.hpp
/// A graph as read from YAML, flattened: composites expanded into scoped
/// leaf components, exposed ports resolved to inner ports, overrides
/// applied. Every item remembers where in which file it was written, so
/// that errors found later (unknown types, bad parameters, type mismatches)
/// still point at file:line:column.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/graph.hpp"

namespace ganglion {

/// A place in a config file (1-based line and column), or a command-line option.
struct SourceLocation {
  std::string file;  ///< path as given, or "--set"
  int line = 0;      ///< 1-based; 0 when not from a file
  int column = 0;    ///< 1-based

  /// "file:line:column" (or just file when line is 0).
  std::string str() const;
};

/// A parameter value as written: a scalar or a list of scalars, still text,
/// converted once the component's declared parameter types are known.
struct RawParam {
  bool is_list = false;
  std::string scalar;             ///< when !is_list
  std::vector<std::string> list;  ///< when is_list
  SourceLocation where;
};

/// One leaf component of the flattened graph.
struct ComponentSpec {
  std::string name;                        ///< scoped: "hand.index.ctrl"
  std::string type;                        ///< "controllers.pd"
  std::string thread;                      ///< rate group
  std::map<std::string, RawParam> params;  ///< by parameter name
  std::vector<std::string> scope;          ///< enclosing composites: {"hand", "index"}
  SourceLocation where;                    ///< of the component's entry
};

/// One connection between leaf ports.
struct ConnectionSpec {
  std::string from;  ///< "component.port" of an output (leaf names)
  std::string to;    ///< "component.port" of an input
  ConnectionOptions options;
  SourceLocation where;
};

/// One composite, for drawing: its scoped name and where it came from.
struct CompositeSpec {
  std::string name;  ///< scoped: "hand.index"
  std::string file;  ///< the file its body was read from
  SourceLocation where;
};

}  // namespace ganglion

namespace YAML {
class Node;
}

namespace ganglion {

/// A top-level section of the config that is not part of the graph itself
/// (`record:`, `dds:`): handed to the service of that name (service.hpp).
struct SectionSpec {
  std::string name;                        ///< the key
  std::shared_ptr<const YAML::Node> node;  ///< its value
  SourceLocation where;                    ///< of the key
};

/// A flattened graph description.
struct GraphSpec {
  std::filesystem::path file;  ///< the top-level config
  int schema_version = 1;
  std::vector<std::string> plugins;                ///< names or paths, in order
  std::vector<SourceLocation> plugin_locations;    ///< where each of `plugins` was named
  std::vector<std::filesystem::path> plugin_path;  ///< directories, absolute
  std::vector<RateGroupSpec> threads;              ///< in declaration order
  std::vector<ComponentSpec> components;           ///< in declaration order (depth first)
  std::vector<ConnectionSpec> connections;
  std::vector<CompositeSpec> composites;
  std::vector<SectionSpec> sections;  ///< in file order
};

/// Parses a connection policy: "latest", "queue(N)" or "delay(1)".
/// Throws ConfigError (without location) on anything else.
ConnectionOptions parse_connection_policy(const std::string& text);

/// "latest", "queue(8)", "delay(1)".
std::string to_string(const ConnectionOptions& options);

}  // namespace ganglion
