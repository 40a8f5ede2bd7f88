#pragma once
/// @file cli.hpp
/// The `ganglion` command line, as a function so tests can run it in-process.
///
///     ganglion run FILE [--deterministic] [--duration S] [--set k=v]... [--record c.port=F.csv]...
///                       [--overrun skip|catch_up|stop] [--stop-after N] [--no-mlock]
///     ganglion check FILE [--set k=v]...
///     ganglion list [--plugin-path DIR]...
///     ganglion graph FILE [--set k=v]...
///
/// Exit codes: 0 success, 1 a user error (bad config, missing plugin, a
/// component fault during a run; the message is on stderr), 2 a usage error.

#include <iosfwd>
#include <string>
#include <vector>

#include "runtime/graph_spec.hpp"
#include "runtime/plugin_registry.hpp"

namespace ganglion::cli {

/// Runs the command line; writes results to `out` and messages to `err`.
int main(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// `ganglion list`: every registered type with its ports and parameters.
void print_types(const PluginRegistry& registry, std::ostream& out);

/// `ganglion graph`: Graphviz DOT of the flattened graph, composites as
/// clusters, threads as fill colours, non-default policies on the edges.
void print_dot(const GraphSpec& spec, std::ostream& out);

}  // namespace ganglion::cli
