#pragma once
/// @file graph_loader.hpp
/// Reads a YAML graph config into a flattened GraphSpec. The format is
/// documented in docs/graph-format.md; in short:
///
///     ganglion: 1                      # schema version
///     plugins: [ganglion_sim, ganglion_controllers]
///     plugin_path: [plugins]           # optional, relative to this file
///     threads:
///       control: {rate_hz: 1000, priority: 80, cpu: 1}
///     components:
///       plant: {type: sim.point_mass, thread: control, params: {mass: 1.0}}
///       arm:                           # a composite, inline ...
///         composite: {components: {...}, connections: [...], expose: {...}}
///       hand: {include: hand.yaml, set: {index.pd.kp: [40]}}   # ... or from a file
///     connections:
///       - plant.state -> arm.state
///       - arm.effort -> plant.effort [delay(1)]
///
/// Composites nest to any depth; their components get scoped names
/// ("hand.index.pd") and are reachable from outside only through the ports
/// their `expose:` names. Overrides `component.param=value` (the command
/// line's --set) apply after flattening.

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/graph_spec.hpp"

namespace ganglion {

/// Reads, checks and flattens the graph config `file`, then applies
/// `overrides` ("hand.index.pd.kp=40", the value in YAML syntax). Every
/// error is a ConfigError starting with file:line:column.
/// The top-level keys of the graph itself (every other top-level key is a
/// service section).
const std::vector<std::string>& graph_top_level_keys();

GraphSpec load_graph_spec(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {});

/// Applies one override "scoped.component.param=value" to a flattened spec.
void apply_override(GraphSpec& spec, const std::string& assignment);

}  // namespace ganglion
