#pragma once
// Small components for runtime tests: a counter source, a gain, a sink that
// records what it saw, and a "plant" whose input has no feedthrough.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/component.hpp"
#include "runtime/graph.hpp"

namespace ganglion::test {

/// Adds a configured component of class C to `group` as `name` (type "test.<name>").
template <class C>
C& add(Graph& g, const std::string& name, const std::string& group) {
  auto c = std::make_unique<C>();
  C& ref = *c;
  g.add(name, "test." + name, std::move(c), group);
  ref.configure(Params());
  return ref;
}

/// Writes 1, 2, 3, ... (as double) on every tick.
class Counter final : public Component {
 public:
  Output<double> out{this, "out", "tick count"};
  double next = 1.0;

 protected:
  UpdateStatus update(const Tick&) noexcept override {
    out.write(next);
    next += 1.0;
    return UpdateStatus::kOk;
  }
};

/// out = gain * in; records the order in which components ran.
class Gain final : public Component {
 public:
  Input<double> in{this, "in", "input"};
  Output<double> out{this, "out", "gain * in"};
  double gain = 2.0;
  std::vector<std::string>* trace = nullptr;

 protected:
  UpdateStatus update(const Tick&) noexcept override {
    if (trace != nullptr) trace->push_back(name());  // test-only; not an RT component
    out.write(gain * in.value());
    return UpdateStatus::kOk;
  }
};

/// Records every value it receives (preallocated: safe for allocation tests).
class Recorder final : public Component {
 public:
  Input<double> in{this, "in", "recorded input", {.required = false}};
  std::vector<double> seen;
  std::vector<Freshness> freshness;

  Recorder() {
    seen.reserve(100000);
    freshness.reserve(100000);
  }

 protected:
  UpdateStatus update(const Tick&) noexcept override {
    if (seen.size() < seen.capacity()) {
      seen.push_back(in.value());
      freshness.push_back(in.freshness());
    }
    return UpdateStatus::kOk;
  }
};

/// A plant: out depends on its state only; in (no feedthrough) drives the state.
class Integrator final : public Component {
 public:
  Input<double> in{this, "in", "rate", {.required = true, .feedthrough = false}};
  Output<double> out{this, "out", "state"};
  double x = 0.0;

 protected:
  UpdateStatus update(const Tick&) noexcept override {
    out.write(x);
    return UpdateStatus::kOk;
  }
  void advance(const Tick& tick) noexcept override { x += tick.period() * in.value(); }
};

/// Faults on the first tick with index >= `fail_at`.
class Faulty final : public Component {
 public:
  Output<double> out{this, "out", "value"};
  std::uint64_t fail_at = 3;

 protected:
  UpdateStatus update(const Tick& tick) noexcept override {
    if (tick.index >= fail_at) {  // >=: the real-time executor may skip releases
      fault("injected fault");
      return UpdateStatus::kFault;
    }
    out.write(1.0);
    return UpdateStatus::kOk;
  }
};

}  // namespace ganglion::test
