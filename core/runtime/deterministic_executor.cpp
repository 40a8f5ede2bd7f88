#include "runtime/deterministic_executor.hpp"

#include "runtime/errors.hpp"
#include "runtime/rate_group.hpp"

namespace ganglion {

DeterministicExecutor::DeterministicExecutor(Graph& graph) : graph_(graph) {
  if (!graph_.finalized()) throw GraphError("deterministic executor: graph is not finalized");
  next_tick_.assign(graph_.groups().size(), 0);
}

void DeterministicExecutor::start() {
  if (running_) throw LifecycleError("deterministic executor: already started");
  graph_.clear_emergency_stop();  // an emergency stop lasts one run
  activate_all(graph_);
  next_tick_.assign(graph_.groups().size(), 0);
  now_ns_ = 0;
  running_ = true;
}

RunStatus DeterministicExecutor::run_for(std::int64_t duration_ns) {
  RunStatus status;
  if (!running_) throw LifecycleError("deterministic executor: run_for() before start()");
  const std::int64_t end = now_ns_ + duration_ns;
  auto& groups = graph_.groups();
  for (;;) {
    // The group whose next release is earliest; the first declared on ties.
    std::size_t best = groups.size();
    std::int64_t best_time = end;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::int64_t t = static_cast<std::int64_t>(next_tick_[g]) * groups[g].period_ns;
      if (t < best_time) {
        best = g;
        best_time = t;
      }
    }
    if (best == groups.size()) break;
    const Tick tick{best_time, groups[best].period_ns, next_tick_[best],
                    graph_.emergency_stop_requested()};
    const GroupTickResult r = run_group_tick(groups[best], tick);
    ++next_tick_[best];
    ++status.ticks;
    if (r.faults > 0) {
      status.faulted = true;
      for (Component* c : groups[best].order) {
        if (c->state() == State::kError) {
          status.fault = c->name() + ": " + c->fault_reason();
          break;
        }
      }
      now_ns_ = best_time;
      return status;
    }
  }
  now_ns_ = end;
  return status;
}

void DeterministicExecutor::stop() noexcept {
  if (!running_) return;
  shutdown_error_ = deactivate_all(graph_);
  running_ = false;
}

}  // namespace ganglion
