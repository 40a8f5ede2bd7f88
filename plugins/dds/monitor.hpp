#pragma once
/// @file monitor.hpp
/// `ganglion monitor`: look at a DDS domain from outside a running graph.
///
///     ganglion monitor list   [--domain N] [--wait S]
///     ganglion monitor echo   TOPIC [--domain N] [--count N] [--duration S]
///     ganglion monitor status [--namespace NS] [--domain N] [--once] [--duration S]
///
/// list: participants, and every topic with its type and its writers and
/// readers, from Cyclone's built-in discovery topics. echo: prints the
/// samples of a topic whose type is one of ganglion's (found by discovery).
/// status: component states and loop statistics of a running graph, redrawn
/// in place on a terminal.
/// This header does not include Cyclone DDS, so the CLI stays free of it.

#include <ostream>
#include <string>
#include <vector>

namespace ganglion::dds {

/// Runs `ganglion monitor <args...>`; returns the process exit code
/// (0 ok, 1 nothing found / failure, 2 usage error).
int monitor_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace ganglion::dds
