#pragma once
/// @file graph_builder.hpp
/// Turns a flattened GraphSpec into a finalized Graph: loads the plugins it
/// names, makes and configures each component (its parameters converted to
/// the declared types and checked), connects the ports and finalizes.
/// Errors point at the config line that caused them.

#include <memory>
#include <vector>

#include "runtime/errors.hpp"
#include "runtime/graph.hpp"
#include "runtime/graph_spec.hpp"
#include "runtime/plugin_registry.hpp"
#include "runtime/service.hpp"

namespace ganglion {

/// Converts a parameter as written to the declared type of `spec`, then
/// checks it (type, range). Errors start with the parameter's location.
ParamValue convert_param(const RawParam& raw, const ParamSpec& spec, const std::string& owner);

/// Loads the spec's plugins into `registry` (searching the spec's
/// plugin_path first), then builds the graph, attaches the services of the
/// spec's sections (Graph::services(); whoever runs the graph drives them)
/// and finalizes it.
std::unique_ptr<Graph> build_graph(const GraphSpec& spec, PluginRegistry& registry);

/// Where in the config the components a GraphError names were declared
/// (for a cycle: the connection from its first to its second component).
SourceLocation locate(const GraphSpec& spec, const GraphError& error);

/// What `ganglion check` adds to building: activates every component of the
/// finalized `graph` in the order a run would (activate_all), then
/// deactivates them all again, without running a tick, starting a service or
/// touching the network. A component that fails to activate (a start-up
/// condition, an input it needs) is a ConfigError at its config entry's
/// file:line:column; those already active are deactivated first.
void check_activation(const GraphSpec& spec, Graph& graph);

/// As build_graph, but leaves finalize() to the caller, who may add taps
/// first. Finalize errors then carry no file name.
std::unique_ptr<Graph> build_unfinalized_graph(const GraphSpec& spec, PluginRegistry& registry);

/// Makes the service of every section of the spec (the plugins must be
/// loaded). A section no loaded service handles is an error at its key,
/// listing the graph's own keys and the known sections. The builders call
/// it, attach each service and hand it to the graph (Graph::services()).
std::vector<std::shared_ptr<Service>> make_services(const GraphSpec& spec,
                                                    const PluginRegistry& registry);

}  // namespace ganglion
