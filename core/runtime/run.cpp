#include "runtime/run.hpp"

#include <algorithm>
#include <chrono>

#include "runtime/run_view.hpp"

namespace ganglion {

DeterministicRun run_deterministic(
    Graph& graph, std::int64_t duration_ns,
    const std::function<void(const DeterministicExecutor&)>& between, std::int64_t slice_ns) {
  const auto wall0 = std::chrono::steady_clock::now();
  DeterministicExecutor exec(graph);
  exec.start();
  const DeterministicRunView view(exec, graph);
  try {
    for (const auto& s : graph.services()) s->start(view);
  } catch (...) {
    exec.stop();
    for (const auto& s : graph.services()) s->stop();
    throw;
  }
  DeterministicRun run;
  while (exec.now_ns() < duration_ns && !run.status.faulted) {
    const RunStatus s = exec.run_for(std::min(slice_ns, duration_ns - exec.now_ns()));
    run.status.ticks += s.ticks;
    run.status.faulted = s.faulted;
    run.status.fault = s.fault;
    for (const auto& service : graph.services()) service->poll();
    if (between) between(exec);
  }
  exec.stop();
  for (const auto& s : graph.services()) s->stop();
  run.simulated_ns = exec.now_ns();
  run.tick_counts = exec.tick_counts();
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return run;
}

}  // namespace ganglion
