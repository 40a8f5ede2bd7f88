#pragma once
/// @file run_view.hpp
/// RunView (service.hpp) for the two executors, so that whoever drives a
/// run can hand its services a view of it.

#include "runtime/deterministic_executor.hpp"
#include "runtime/graph.hpp"
#include "runtime/realtime_executor.hpp"
#include "runtime/service.hpp"

namespace ganglion {

/// A deterministic run: simulated time, no loop statistics.
class DeterministicRunView final : public RunView {
 public:
  DeterministicRunView(const DeterministicExecutor& executor, const Graph& graph)
      : executor_(executor), graph_(graph) {}
  bool realtime() const override { return false; }
  std::int64_t now_ns() const override { return executor_.now_ns(); }
  std::vector<const GroupStatistics*> statistics() const override { return {}; }
  std::vector<const Component*> components() const override {
    const auto all = graph_.components();
    return {all.begin(), all.end()};
  }

 private:
  const DeterministicExecutor& executor_;
  const Graph& graph_;
};

/// A real-time run: wall-clock time since t0 and the groups' statistics.
class RealtimeRunView final : public RunView {
 public:
  RealtimeRunView(const RealtimeExecutor& executor, const Graph& graph)
      : executor_(executor), graph_(graph) {}
  bool realtime() const override { return true; }
  std::int64_t now_ns() const override { return executor_.elapsed_ns(); }
  std::vector<const GroupStatistics*> statistics() const override {
    std::vector<const GroupStatistics*> out;
    for (const auto& s : executor_.statistics()) out.push_back(s.get());
    return out;
  }
  std::vector<const Component*> components() const override {
    const auto all = graph_.components();
    return {all.begin(), all.end()};
  }

 private:
  const RealtimeExecutor& executor_;
  const Graph& graph_;
};

}  // namespace ganglion
