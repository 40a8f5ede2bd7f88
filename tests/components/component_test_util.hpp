#pragma once
/// @file component_test_util.hpp
/// Helpers for the standard-component suites: make a component of a
/// registered type with parameters (validated against its specs, as the
/// graph builder does), a source that writes what a function computes from
/// the tick, a sink that records what arrived, and a zero-allocation check
/// over active ticks.

#include <doctest/doctest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/component.hpp"
#include "runtime/component_type.hpp"
#include "runtime/deterministic_executor.hpp"
#include "runtime/graph.hpp"
#include "support/alloc_counter.hpp"

namespace ganglion::test {

/// Adds a component of class C (a registered type) as `name` in `group`,
/// configured with `params` after resolving them against C's specs.
template <class C>
C& make(Graph& g, const std::string& name, const std::string& group, const Params& params) {
  return static_cast<C&>(instantiate(g, component_type<C>(), name, group, params));
}

/// Adds a test component of class C (not a registered type), configured
/// with no parameters.
template <class C>
C& add_plain(Graph& g, const std::string& name, const std::string& group) {
  auto c = std::make_unique<C>();
  C& ref = *c;
  g.add(name, "test." + name, std::move(c), group);
  ref.configure(Params());
  return ref;
}

/// Configures a fresh C with `params` outside any graph; for error tests.
template <class C>
void configure_alone(const Params& params) {
  Graph g;
  g.add_group({.name = "g", .rate_hz = 1000});
  make<C>(g, "c", "g", params);
}

/// Writes fill(tick, value) on every tick (fill returns false to skip a tick).
template <class T>
class Source final : public Component {
 public:
  Output<T> out{this, "out", "generated value"};
  std::function<bool(const Tick&, T&)> fill;

 protected:
  UpdateStatus update(const Tick& tick) noexcept override {
    if (fill && fill(tick, out.value())) out.commit();
    return UpdateStatus::kOk;
  }
};

/// Records every fresh value with its tick time (preallocated).
template <class T>
class Sink final : public Component {
 public:
  Input<T> in{this, "in", "recorded input", {.required = false}};
  std::vector<T> seen;
  std::vector<double> time;  // tick time of each record, s

  explicit Sink(std::size_t capacity = 200000) {
    seen.reserve(capacity);
    time.reserve(capacity);
  }

 protected:
  UpdateStatus update(const Tick& tick) noexcept override {
    if (in.is_fresh() && seen.size() < seen.capacity()) {
      seen.push_back(in.value());
      time.push_back(tick.time());
    }
    return UpdateStatus::kOk;
  }
};

/// Runs `exec` for `warmup_ns`, then for `measured_ns` under an
/// AllocationGuard; checks no fault and zero allocations in the second part.
inline void check_no_allocation(DeterministicExecutor& exec, std::int64_t warmup_ns,
                                std::int64_t measured_ns) {
  const RunStatus w = exec.run_for(warmup_ns);
  REQUIRE_FALSE(w.faulted);
  if (!allocation_counting_available()) {
    MESSAGE("allocation counting unavailable in this build; skipped");
    const RunStatus s = exec.run_for(measured_ns);
    REQUIRE_FALSE(s.faulted);
    return;
  }
  std::uint64_t count = 0;
  RunStatus s;
  {
    AllocationGuard guard;
    s = exec.run_for(measured_ns);
    count = guard.count();
  }
  REQUIRE_FALSE(s.faulted);
  CHECK(s.ticks > 0);
  CHECK(count == 0);
}

/// Expects configure_alone<C>(params) to throw a ConfigError whose message
/// contains `needle`.
template <class C>
void check_config_error(const Params& params, const std::string& needle) {
  try {
    configure_alone<C>(params);
    FAIL("no ConfigError; expected one mentioning '" << needle << "'");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    INFO("message: " << msg);
    CHECK(msg.find(needle) != std::string::npos);
  }
}

}  // namespace ganglion::test
