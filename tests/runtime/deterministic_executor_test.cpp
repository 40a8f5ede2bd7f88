// Deterministic executor: order within and across groups, multi-rate tick
// counts, plant/advance semantics, faults, bit-identical repeats.
#include <doctest/doctest.h>

#include <cstring>

#include "runtime/deterministic_executor.hpp"
#include "runtime/test_components.hpp"

using namespace ganglion;
using namespace ganglion::test;

TEST_CASE("groups released together run in declaration order; rates are honoured") {
  Graph g;
  g.add_group({.name = "planner", .rate_hz = 100});
  g.add_group({.name = "control", .rate_hz = 1000});
  std::vector<std::string> trace;
  auto& src = add<Counter>(g, "src", "planner");
  auto& slow = add<Gain>(g, "slow", "planner");
  auto& fast = add<Gain>(g, "fast", "control");
  auto& rec = add<Recorder>(g, "rec", "control");
  slow.trace = &trace;
  fast.trace = &trace;
  trace.reserve(1000);
  g.connect("src.out", "slow.in");
  g.connect("slow.out", "fast.in");  // across groups: latest value
  g.connect("fast.out", "rec.in");
  g.finalize();
  DeterministicExecutor exec(g);
  exec.start();
  const RunStatus status = exec.run_for(20'000'000);  // 20 ms
  exec.stop();
  CHECK_FALSE(status.faulted);
  CHECK(exec.tick_counts() == std::vector<std::uint64_t>{2, 20});
  CHECK(status.ticks == 22);
  REQUIRE(trace.size() == 22);
  CHECK(trace[0] == "slow");  // t = 0: planner first (declared first)
  CHECK(trace[1] == "fast");
  CHECK(trace[11] == "slow");  // t = 10 ms
  // control sees the planner's value from the same instant: src 1 -> slow 2 -> fast 4.
  REQUIRE(rec.seen.size() == 20);
  CHECK(rec.seen[0] == 4.0);
  CHECK(rec.seen[9] == 4.0);
  CHECK(rec.seen[10] == 8.0);
  CHECK(src.state() == State::kInactive);
}

TEST_CASE("a plant publishes its state first and integrates this tick's input last") {
  Graph g;
  g.add_group({.name = "control", .rate_hz = 1000});
  auto& plant = add<Integrator>(g, "plant", "control");
  auto& ctrl = add<Gain>(g, "ctrl", "control");
  ctrl.gain = -1.0;
  plant.x = 1.0;
  g.connect("plant.out", "ctrl.in");
  g.connect("ctrl.out", "plant.in");
  g.finalize();
  DeterministicExecutor exec(g);
  exec.start();
  exec.run_for(3'000'000);
  // x_{k+1} = x_k + dt * (-x_k), exactly, with the same tick's input.
  double x = 1.0;
  for (int k = 0; k < 3; ++k) x += 1e-3 * -x;
  CHECK(plant.x == x);
  exec.stop();
}

TEST_CASE("a fault stops the run at the end of the tick; stop() deactivates the rest") {
  Graph g;
  g.add_group({.name = "control", .rate_hz = 1000});
  add<Faulty>(g, "faulty", "control");
  auto& rec = add<Recorder>(g, "rec", "control");
  g.connect("faulty.out", "rec.in");
  g.finalize();
  DeterministicExecutor exec(g);
  exec.start();
  const RunStatus status = exec.run_for(10'000'000);
  CHECK(status.faulted);
  CHECK(status.fault == "faulty: injected fault");
  CHECK(status.ticks == 4);
  CHECK(rec.seen.size() == 4);  // the faulting tick still finished
  exec.stop();
  CHECK(rec.state() == State::kInactive);
  CHECK(g.find("faulty")->state() == State::kError);
}

TEST_CASE("run_for() continues where it left off") {
  Graph g;
  g.add_group({.name = "control", .rate_hz = 1000});
  add<Counter>(g, "src", "control");
  auto& rec = add<Recorder>(g, "rec", "control");
  g.connect("src.out", "rec.in");
  g.finalize();
  DeterministicExecutor exec(g);
  exec.start();
  for (int i = 0; i < 10; ++i) exec.run_for(500'000);  // half a period each
  CHECK(exec.now_ns() == 5'000'000);
  CHECK(rec.seen.size() == 5);
  CHECK(rec.seen.back() == 5.0);
  exec.stop();
}
