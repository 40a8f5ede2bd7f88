#pragma once
/// @file deterministic_executor.hpp
/// Runs every rate group of a graph in the calling thread on a simulated
/// clock. The same graph, parameters and seeds give bit-identical outputs,
/// run after run, and a simulation runs as fast as the machine allows.
///
/// Order (fixed and documented): ticks run in order of release time; group g
/// releases tick k at k * period(g) ns. Ticks of several groups released at
/// the same instant run in the order the groups were declared. Within a tick
/// the group's schedule applies (see run_group_tick).

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/graph.hpp"

namespace ganglion {

/// Outcome of a run.
struct RunStatus {
  std::uint64_t ticks = 0;  ///< group ticks run by this call
  bool faulted = false;     ///< a component entered `error`; the run stopped
  std::string fault;        ///< "<component>: <reason>" of the first fault
};

/// Single-threaded executor on a simulated clock.
class DeterministicExecutor {
 public:
  /// The graph must be finalized and every component configured.
  explicit DeterministicExecutor(Graph& graph);

  /// Activates every component (see activate_all) and sets the clock to 0.
  void start();
  /// Runs every tick released in [now, now + duration_ns), then sets the
  /// clock to now + duration_ns. Stops early at the end of a tick in which
  /// a component faulted. Does not allocate unless a fault is reported.
  RunStatus run_for(std::int64_t duration_ns);
  /// Deactivates every active component in reverse order (safe state).
  void stop() noexcept;
  /// What failed to deactivate at stop() (see deactivate_all), empty if nothing.
  const std::string& shutdown_error() const { return shutdown_error_; }

  /// Simulated time, ns since start().
  std::int64_t now_ns() const { return now_ns_; }
  /// Ticks run so far by group, in declaration order.
  const std::vector<std::uint64_t>& tick_counts() const { return next_tick_; }

 private:
  Graph& graph_;
  std::vector<std::uint64_t> next_tick_;  // per group: index of the next tick
  std::int64_t now_ns_ = 0;
  bool running_ = false;
  std::string shutdown_error_;
};

}  // namespace ganglion
