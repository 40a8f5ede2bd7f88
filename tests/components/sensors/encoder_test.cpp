// sensors.encoder: exact quantisation, noise statistics, seeded determinism,
// pass-through, configuration errors, zero allocation.
#include <doctest/doctest.h>

#include <cmath>

#include "component_test_util.hpp"
#include "runtime/errors.hpp"
#include "sensors/encoder.hpp"

using namespace ganglion;
using namespace ganglion::test;
using ganglion::components::Encoder;

namespace {

/// A graph: source of JointState -> encoder -> sink, at 1 kHz.
struct Rig {
  Graph g;
  Source<JointState>* src = nullptr;
  Encoder* enc = nullptr;
  Sink<JointState>* sink = nullptr;

  explicit Rig(const Params& p) {
    g.add_group({.name = "g", .rate_hz = 1000});
    src = &add_plain<Source<JointState>>(g, "src", "g");
    enc = &make<Encoder>(g, "enc", "g", p);
    sink = &add_plain<Sink<JointState>>(g, "sink", "g");
    g.connect("src.out", "enc.state");
    g.connect("enc.measured", "sink.in");
    g.finalize();
  }
};

JointState state(std::initializer_list<double> q) {
  JointState s(static_cast<int>(q.size()));
  int i = 0;
  for (double v : q) {
    s.q[i] = v;
    s.qdot[i] = 10.0 + i;
    s.effort[i] = 20.0 + i;
    ++i;
  }
  return s;
}

}  // namespace

TEST_CASE("quantisation rounds to the nearest multiple of the resolution, exactly") {
  Rig rig(Params().set("resolution", std::vector<double>{0.01, 0.5, 0.0}));
  // Each row: input q, and the hand-derived grid index k of each joint (output = k * r).
  struct Case {
    JointState in;
    double k0, k1;
  };
  std::vector<Case> cases = {
      {state({0.123, 0.74, 0.3333}), 12, 1},    // 12.3 -> 12, 1.48 -> 1
      {state({0.126, 0.75, -7.25}), 13, 2},     // 12.6 -> 13, 1.5 -> 2 (half away from zero)
      {state({-0.126, -0.75, 1e-3}), -13, -2},  // symmetric
      {state({-0.004, 0.2499, 2.0}), 0, 0},     // -0.4 -> -0 (== 0), 0.4998 -> 0
  };
  std::size_t tick = 0;
  rig.src->fill = [&](const Tick&, JointState& s) {
    if (tick >= cases.size()) return false;
    s = cases[tick++].in;
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  exec.run_for(4'000'000);
  exec.stop();
  REQUIRE(rig.sink->seen.size() == cases.size());
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const JointState& y = rig.sink->seen[c];
    CHECK(y.q[0] == cases[c].k0 * 0.01);
    CHECK(y.q[1] == cases[c].k1 * 0.5);
    CHECK(y.q[2] == cases[c].in.q[2]);  // resolution 0: unchanged
    CHECK(std::abs(y.q[0] - cases[c].in.q[0]) <= 0.005 + 1e-15);
    // Position only: qdot and effort are zero by default.
    CHECK(y.qdot.isZero(0.0));
    CHECK(y.effort.isZero(0.0));
  }
}

TEST_CASE("noise has the configured mean and standard deviation; output stays on the grid") {
  const double s0 = 0.1, s1 = 0.02;
  const int N = 20000;
  Rig rig(Params().set("noise_stddev", std::vector<double>{s0, s1}).set("seed", std::int64_t{42}));
  rig.src->fill = [](const Tick&, JointState& s) {
    s = state({1.0, -2.0});
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  exec.run_for(std::int64_t{N} * 1'000'000);
  exec.stop();
  REQUIRE(rig.sink->seen.size() == static_cast<std::size_t>(N));
  const double truth[2] = {1.0, -2.0}, sigma[2] = {s0, s1};
  for (int j = 0; j < 2; ++j) {
    double sum = 0.0, sum2 = 0.0;
    for (const JointState& y : rig.sink->seen) sum += y.q[j];
    const double mean = sum / N;
    for (const JointState& y : rig.sink->seen) sum2 += (y.q[j] - mean) * (y.q[j] - mean);
    const double sd = std::sqrt(sum2 / (N - 1));
    // 5 standard errors: sigma / sqrt(N) for the mean, sigma / sqrt(2 (N - 1)) for the sd.
    CHECK(std::abs(mean - truth[j]) < 5.0 * sigma[j] / std::sqrt(N));
    CHECK(std::abs(sd - sigma[j]) < 5.0 * sigma[j] / std::sqrt(2.0 * (N - 1)));
  }

  // With a resolution too, every sample is a multiple of it.
  Rig grid(Params()
               .set("noise_stddev", std::vector<double>{0.05})
               .set("resolution", std::vector<double>{0.125})
               .set("seed", std::int64_t{3}));
  grid.src->fill = [](const Tick&, JointState& s) {
    s = state({0.3});
    return true;
  };
  DeterministicExecutor e2(grid.g);
  e2.start();
  e2.run_for(1'000'000'000);
  e2.stop();
  REQUIRE(grid.sink->seen.size() == 1000);
  int distinct_changes = 0;
  for (std::size_t k = 0; k < grid.sink->seen.size(); ++k) {
    const double y = grid.sink->seen[k].q[0];
    CHECK(y / 0.125 == std::round(y / 0.125));  // 0.125 = 2^-3: the ratio is exact
    if (k > 0 && y != grid.sink->seen[k - 1].q[0]) ++distinct_changes;
  }
  CHECK(distinct_changes > 100);  // the noise does move it across grid lines
}

TEST_CASE("the same seed gives the same sequence; another seed another; re-activation restarts") {
  auto run = [](std::int64_t seed, int runs) {
    Rig rig(Params().set("noise_stddev", std::vector<double>{0.3, 0.3}).set("seed", seed));
    rig.src->fill = [](const Tick&, JointState& s) {
      s = state({0.0, 0.0});
      return true;
    };
    DeterministicExecutor exec(rig.g);
    for (int r = 0; r < runs; ++r) {
      exec.start();
      exec.run_for(100'000'000);
      exec.stop();
    }
    return rig.sink->seen;
  };
  const auto a = run(7, 1), b = run(7, 1), c = run(8, 1), twice = run(7, 2);
  REQUIRE(a.size() == 100);
  REQUIRE(twice.size() == 200);
  bool all_same = true, any_diff = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    all_same = all_same && a[k].q == b[k].q && twice[100 + k].q == a[k].q;
    any_diff = any_diff || a[k].q != c[k].q;
  }
  CHECK(all_same);
  CHECK(any_diff);
  CHECK(a[0].q[0] != a[0].q[1]);  // one draw per joint
}

TEST_CASE("pass_through copies qdot and effort; a stale input is not re-measured") {
  Rig rig(Params().set("pass_through", true).set("resolution", std::vector<double>{0.1, 0.1}));
  rig.src->fill = [](const Tick& t, JointState& s) {
    if (t.index % 2 == 1) return false;  // every other tick only
    s = state({0.44, 0.46});
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  exec.run_for(10'000'000);
  exec.stop();
  REQUIRE(rig.sink->seen.size() == 5);
  const JointState& y = rig.sink->seen[0];
  CHECK(y.q[0] == 4 * 0.1);
  CHECK(y.q[1] == 5 * 0.1);
  CHECK(y.qdot[0] == 10.0);
  CHECK(y.qdot[1] == 11.0);
  CHECK(y.effort[1] == 21.0);
}

TEST_CASE("a state of the wrong size is a fault") {
  Rig rig(Params().set("resolution", std::vector<double>{0.1, 0.1}));
  rig.src->fill = [](const Tick&, JointState& s) {
    s = state({0.1, 0.2, 0.3});
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  const RunStatus st = exec.run_for(3'000'000);
  exec.stop();
  CHECK(st.faulted);
  CHECK(st.fault.find("wrong number of joints") != std::string::npos);
}

TEST_CASE("configuration errors name the parameter") {
  check_config_error<Encoder>(Params()
                                  .set("resolution", std::vector<double>{0.1, 0.1})
                                  .set("noise_stddev", std::vector<double>{0.1}),
                              "'noise_stddev' (1 entries)");
  check_config_error<Encoder>(Params().set("resolution", std::vector<double>{-0.1}), "resolution");
  check_config_error<Encoder>(Params().set("resolutoin", std::vector<double>{0.1}), "resolutoin");
}

TEST_CASE("no allocation in active ticks") {
  Rig rig(Params()
              .set("resolution", std::vector<double>{1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4})
              .set("noise_stddev", std::vector<double>{1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3})
              .set("seed", std::int64_t{1}));
  rig.src->fill = [](const Tick& t, JointState& s) {
    s.set_zero(7);
    s.q.setConstant(std::sin(t.time()));
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  check_no_allocation(exec, 10'000'000, 1'000'000'000);
  exec.stop();
}
