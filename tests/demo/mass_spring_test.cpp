// The mass-spring-damper demo graph: settling time against the closed form, no
// allocation in active ticks, bit-identical repeats.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <vector>

#include "demo/mass_spring.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/deterministic_executor.hpp"
#include "support/alloc_counter.hpp"

using namespace ganglion;

TEST_CASE("2% settling time and overshoot within 2% of the closed form") {
  for (const double zeta : {1.0, 0.2, 2.0, 0.7}) {
    CAPTURE(zeta);
    demo::MassSpringCase c;
    c.zeta = zeta;
    const SecondOrderSystem sys = demo::system_of(c);
    const demo::MassSpringRun run = demo::run_mass_spring(c);
    const double ts = sys.settling_time(0.02);
    CHECK(std::abs(run.measured.settling_time - ts) / ts < 0.02);
    CHECK(std::abs(run.measured.overshoot - sys.overshoot()) <
          0.02 * std::fmax(sys.overshoot(), 0.05));
  }
}

TEST_CASE("active ticks of the demo graph allocate nothing") {
  if (!test::allocation_counting_available()) {
    MESSAGE("allocation counting is unavailable in sanitizer builds");
    return;
  }
  demo::MassSpringCase c;
  auto graph = demo::build_mass_spring_graph(c);
  auto tap = graph->tap<JointState>("plant.state", 4096);
  graph->finalize();
  DeterministicExecutor exec(*graph);
  exec.start();
  test::AllocationGuard guard;
  const RunStatus status = exec.run_for(2'000'000'000);  // 2000 ticks
  const auto allocations = guard.count();
  exec.stop();
  CHECK_FALSE(status.faulted);
  CHECK(status.ticks == 2000);
  CHECK(allocations == 0);
}

TEST_CASE("the same graph run twice gives bit-identical trajectories") {
  demo::MassSpringCase c;
  c.zeta = 0.2;
  const auto a = demo::run_mass_spring(c);
  const auto b = demo::run_mass_spring(c);
  REQUIRE(a.x.size() == b.x.size());
  REQUIRE(a.x.size() == 5000);  // ticks released in [0, 5 s)
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(a.t.data(), b.t.data(), a.t.size() * sizeof(double)) == 0);
}

TEST_CASE("running in many short slices gives the same bits as one long run") {
  demo::MassSpringCase c;
  auto run_sliced = [&](std::int64_t slice_ns) {
    auto graph = demo::build_mass_spring_graph(c);
    auto tap = graph->tap<JointState>("plant.state", 2000);
    graph->finalize();
    DeterministicExecutor exec(*graph);
    exec.start();
    while (exec.now_ns() < 1'000'000'000) {
      exec.run_for(std::min(slice_ns, 1'000'000'000 - exec.now_ns()));
    }
    exec.stop();
    std::vector<double> x;
    Sample<JointState> s;
    while (tap->pop(s)) x.push_back(s.value.q[0]);
    return x;
  };
  const auto whole = run_sliced(1'000'000'000);
  const auto sliced = run_sliced(300'000);  // 0.3 ms: not a multiple of the period
  REQUIRE(whole.size() == sliced.size());
  CHECK(std::memcmp(whole.data(), sliced.data(), whole.size() * sizeof(double)) == 0);
}
