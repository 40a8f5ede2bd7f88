#pragma once
/// @file component_rig.hpp
/// One component under test in a one-group graph (1 kHz) run by the
/// DeterministicExecutor: its inputs are fed from the test (Graph::feed),
/// one tick at a time, and its outputs read back. Shared by the component
/// suites.

#include <memory>
#include <string>

#include "runtime/component_type.hpp"
#include "runtime/deterministic_executor.hpp"
#include "runtime/graph.hpp"

namespace ganglion::test {

/// Period of the rig's group, ns (1 kHz).
inline constexpr std::int64_t kRigPeriodNs = 1'000'000;

/// Component C, named "c", configured with `given` (checked against its
/// specs, defaults filled in, as the graph builder does).
template <class C>
class Rig {
 public:
  explicit Rig(const Params& given) {
    graph_.add_group({.name = "control", .rate_hz = 1000});
    component_ = static_cast<C*>(&instantiate(graph_, component_type<C>(), "c", "control", given));
  }
  ~Rig() {
    if (exec_) exec_->stop();
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  C& component() { return *component_; }
  Graph& graph() { return graph_; }

  /// An outside source for input `input` of the component (before start()).
  template <class T>
  std::shared_ptr<LatestChannel<T>> feed(const std::string& input) {
    return graph_.feed<T>("c." + input);
  }

  /// Finalizes the graph and activates the component (clock at 0).
  void start() {
    if (!graph_.finalized()) graph_.finalize();
    if (!exec_) exec_ = std::make_unique<DeterministicExecutor>(graph_);
    exec_->start();
  }
  /// Deactivates the component (as at the end of a run).
  void stop() { exec_->stop(); }

  /// Publishes `value` on a feed, stamped now, with a new sequence number.
  template <class T>
  void push(LatestChannel<T>& channel, const T& value) {
    channel.push(Sample<T>{value, exec_->now_ns(), ++seq_});
  }

  /// Runs one tick.
  RunStatus tick() { return exec_->run_for(kRigPeriodNs); }
  /// Runs `n` ticks.
  RunStatus ticks(int n) { return exec_->run_for(n * kRigPeriodNs); }

 private:
  Graph graph_;
  C* component_ = nullptr;
  std::unique_ptr<DeterministicExecutor> exec_;
  std::uint64_t seq_ = 0;
};

}  // namespace ganglion::test
