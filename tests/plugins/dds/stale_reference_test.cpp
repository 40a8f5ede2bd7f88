// controllers.pd with reference_timeout: an outside reference that stops
// arriving goes stale and the controller holds position (deterministic run,
// the reference delivered through a feed as the DDS bridge does).
#include <doctest/doctest.h>

#include "dds_test_graph.hpp"
#include "robotics/types/joint_command.hpp"
#include "runtime/deterministic_executor.hpp"

using namespace ganglion;

namespace {

struct Result {
  double q_at_stale;  // position when the reference went stale (t = 0.2 s), m
  double q_end;       // position at t = 1.5 s, m
  double v_end;       // velocity at t = 1.5 s, m/s
};

// One reference q = 0.5 m stamped at t = 0, then silence; timeout 0.2 s (or 0: never stale).
Result run(double timeout) {
  test::PlantGraph g(1, timeout);
  auto feed = g.graph.feed<JointCommand>("pd.reference");
  g.graph.finalize();
  DeterministicExecutor exec(g.graph);
  exec.start();
  JointCommand ref(1);
  ref.q[0] = 0.5;
  feed->push(Sample<JointCommand>{ref, 0, 1});
  Result r{};
  exec.run_for(201'000'000);  // ticks 0..200: the reference is 0.2 s old at tick 200
  r.q_at_stale = g.plant->state.sample().value.q[0];
  exec.run_for(1'299'000'000);
  r.q_end = g.plant->state.sample().value.q[0];
  r.v_end = g.plant->state.sample().value.qdot[0];
  exec.stop();
  return r;
}

}  // namespace

TEST_CASE("a stale reference makes the PD controller hold where the joint was") {
  const Result held = run(0.2);
  const Result followed = run(0.0);
  // Critically damped, w = 10 rad/s: after 0.2 s the mass is on its way,
  // e(t) = 0.5 (1 + 10 t) e^{-10 t} -> q(0.2) = 0.5 (1 - 3 e^{-2}) = 0.297.
  CHECK(held.q_at_stale == doctest::Approx(0.5 * (1 - 3 * std::exp(-2.0))).epsilon(0.02));
  CHECK(followed.q_end == doctest::Approx(0.5).epsilon(1e-3));
  // Held: it settles near the position of the stale instant, not at 0.5:
  // PD on the hold point from velocity v0 = 5 * 0.5 * 0.2 * 10 e^{-2} = 0.677 m/s
  // overshoots by v0 * t e^{-10 t} <= v0 / (10 e) = 0.025 m, then returns.
  CHECK(held.q_end == doctest::Approx(held.q_at_stale).epsilon(0.01));
  CHECK(std::abs(held.v_end) < 1e-3);
  CHECK(held.q_end < 0.35);
}
