#pragma once
/// @file run.hpp
/// Driving a deterministic run together with the graph's services — what
/// `ganglion run --deterministic`, the demo and the closed-loop tests share.

#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/deterministic_executor.hpp"
#include "runtime/graph.hpp"

namespace ganglion {

/// What a deterministic run did.
struct DeterministicRun {
  RunStatus status;                       ///< ticks, and the first fault if any
  std::int64_t simulated_ns = 0;          ///< simulated time reached
  double wall_seconds = 0;                ///< wall-clock time the run took
  std::vector<std::uint64_t> tick_counts; ///< per group, declaration order
};

/// Runs the finalized `graph` for `duration_ns` of simulated time: starts the
/// executor (activating every component) and then the graph's services, runs
/// slices of at most `slice_ns`, after each calling every service's poll()
/// and then `between` (if given), stops early at a fault, then stops the
/// executor (the safe state: every component deactivated) and the services.
/// Throws what a service's start() throws, after stopping the executor.
DeterministicRun run_deterministic(
    Graph& graph, std::int64_t duration_ns,
    const std::function<void(const DeterministicExecutor&)>& between = nullptr,
    std::int64_t slice_ns = 250'000'000);

}  // namespace ganglion
