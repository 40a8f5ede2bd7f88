#include "runtime/rate_group.hpp"

#include <time.h>

#include <cstdio>
#include <exception>

namespace ganglion {

namespace {
std::int64_t monotonic_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

GroupTickResult run_group_tick(ScheduledGroup& group, const Tick& tick,
                               const ComponentTiming* timing) noexcept {
  GroupTickResult result;
  const std::size_t n = group.order.size();
  for (std::size_t i = 0; i < n; ++i) {
    Component* c = group.order[i];
    if (c->state() != State::kActive) continue;
    const std::int64_t t0 = timing != nullptr ? monotonic_ns() : 0;
    for (InputBase* in : c->inputs()) in->pull();
    if (c->step(tick) == UpdateStatus::kFault) ++result.faults;
    for (OutputBase* out : c->outputs()) out->flush();
    if (timing != nullptr) timing->scratch[i] = monotonic_ns() - t0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Component* c = group.order[i];
    if (c->state() != State::kActive) continue;
    const std::int64_t t0 = timing != nullptr ? monotonic_ns() : 0;
    for (InputBase* in : c->inputs()) {
      if (!in->options().feedthrough) in->pull();
    }
    c->step_advance(tick);
    if (c->state() == State::kError) ++result.faults;
    for (OutputBase* out : c->outputs()) out->flush();
    if (timing != nullptr) timing->histograms[i].add(timing->scratch[i] + monotonic_ns() - t0);
  }
  for (ChannelBase* ch : group.end_tick_channels) ch->end_tick();
  return result;
}

void activate_all(Graph& graph) {
  std::vector<Component*> done;
  try {
    for (ScheduledGroup& g : graph.groups()) {
      for (Component* c : g.order) {
        c->activate();
        done.push_back(c);
      }
    }
  } catch (...) {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      try {
        (*it)->deactivate();
      } catch (...) {
      }
    }
    throw;
  }
}

void deactivate_all(Graph& graph) noexcept {
  auto& groups = graph.groups();
  for (auto g = groups.rbegin(); g != groups.rend(); ++g) {
    for (auto c = g->order.rbegin(); c != g->order.rend(); ++c) {
      if ((*c)->state() != State::kActive) continue;
      try {
        (*c)->deactivate();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ganglion: %s: deactivate failed: %s\n", (*c)->label().c_str(),
                     e.what());
      }
    }
  }
}

}  // namespace ganglion
