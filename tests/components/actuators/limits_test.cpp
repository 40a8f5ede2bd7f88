// actuators.limits: clamps to the model's limits and to effort_limit; trips
// on NaN, Inf, a wrongly sized command, a stale command and a bad state,
// latches and reports the reason, publishes the documented hold (g(q) + PD at
// the trip position, g from the potential energy here) and stays active;
// re-activation clears the trip.
#include <doctest/doctest.h>

#include <cstring>
#include <limits>

#include "actuators/limits.hpp"
#include "component_rig.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/model/data.hpp"
#include "robotics_test_util.hpp"

using namespace ganglion;
using ganglion::components::ActuatorStatus;
using ganglion::components::Limits;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// U(q) = - sum m_i g^T p_Ci from forward kinematics; g = dU/dq by central differences.
JointVector gravity_from_energy(const Model& m, const JointVector& q) {
  Data d(m);
  auto U = [&](const JointVector& x) {
    forward_kinematics(m, d, x);
    double u = 0.0;
    for (int i = 0; i < m.nq(); ++i) {
      const Inertia& in = m.inertias[static_cast<std::size_t>(i)];
      u -= in.mass * m.gravity.dot(d.body_pose[static_cast<std::size_t>(i)] * in.com);
    }
    return u;
  };
  JointVector g(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    JointVector qp = q, qm = q;
    qp[i] += 1e-6;
    qm[i] -= 1e-6;
    g[i] = (U(qp) - U(qm)) / 2e-6;
  }
  return g;
}

JointEffort effort_of(std::initializer_list<double> tau) {
  JointEffort e(static_cast<int>(tau.size()));
  int i = 0;
  for (double v : tau) e.tau[i++] = v;
  return e;
}

struct PandaRig {
  Model model = test::load_model("panda/panda.urdf");
  test::Rig<Limits> rig;
  std::shared_ptr<LatestChannel<JointEffort>> command;
  std::shared_ptr<LatestChannel<JointState>> state;

  explicit PandaRig(Params p) : rig(with_model(std::move(p))) {
    command = rig.feed<JointEffort>("command");
    state = rig.feed<JointState>("state");
    rig.start();
  }
  static Params with_model(Params p) {
    p.set("model", test::model_path("panda/panda.urdf"));
    return p;
  }
  Limits& c() { return rig.component(); }
  const JointVector& out() { return c().effort.sample().value.tau; }
  std::int64_t status() { return c().status.sample().value; }
  void step(const JointEffort& cmd, const JointState& s) {
    rig.push(*command, cmd);
    rig.push(*state, s);
    REQUIRE_FALSE(rig.tick().faulted);
  }
};

JointState panda_state(std::uint64_t salt, const Model& m) {
  auto gen = test::rng(salt);
  JointState s(7);
  s.q.head(7) = test::random_q(m, gen, 0.1);  // (head: GCC 12 misreads a plain copy's size)
  s.qdot.head(7) = test::random_vector(7, gen, 0.5);
  return s;
}

}  // namespace

TEST_CASE("limits: clamps to the smaller of the model's limits and effort_limit") {
  Params p;
  p.set("effort_limit", std::vector<double>{100, 50, 87, 87, 12, 5, 12});
  PandaRig r(p);
  // Panda: 87 N*m on joints 1-4, 12 N*m on 5-7.
  CHECK(r.c().limits()[0] == 87.0);
  CHECK(r.c().limits()[1] == 50.0);
  CHECK(r.c().limits()[5] == 5.0);
  const JointState s = panda_state(1, r.model);
  r.step(effort_of({10, -20, 30, -40, 5, -4, 3}), s);
  CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kPassing));
  CHECK(r.out() == effort_of({10, -20, 30, -40, 5, -4, 3}).tau);
  r.step(effort_of({200, -60, 30, -100, 13, -6, 12}), s);
  CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kClamped));
  CHECK(r.out() == effort_of({87, -50, 30, -87, 12, -5, 12}).tau);
  CHECK(r.c().clamped_ticks() == 1);
  CHECK_FALSE(r.c().tripped());
}

TEST_CASE("limits: NaN, Inf and a wrong size trip into the hold and report why") {
  struct Bad {
    JointEffort command;
    const char* reason;
  };
  for (const Bad& bad :
       {Bad{effort_of({0, 0, kNaN, 0, 0, 0, 0}), "command is not finite (NaN or Inf)"},
        Bad{effort_of({0, 0, 0, 0, 0, 0, -kInf}), "command is not finite (NaN or Inf)"},
        Bad{effort_of({1, 2, 3}), "command has the wrong number of joints"}}) {
    CAPTURE(bad.reason);
    Params p;
    p.set("hold_kp", std::vector<double>{40.0});
    p.set("hold_kd", std::vector<double>{4.0});
    PandaRig r(p);
    const JointState s0 = panda_state(2, r.model);
    r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s0);
    CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kPassing));
    // Trips at s1: q_trip = s1.q, hold = g(q) + 40 (q_trip - q) - 4 qdot.
    JointState s1 = s0;
    s1.q[0] += 0.01;
    r.step(bad.command, s1);
    CHECK(r.c().tripped());
    CHECK(std::strcmp(r.c().trip_reason(), bad.reason) == 0);
    CHECK(r.c().Component::state() == State::kActive);  // not `error`: it keeps publishing
    CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kTripped));
    CHECK(test::max_abs_diff(r.out(), gravity_from_energy(r.model, s1.q) - 4.0 * s1.qdot) < 1e-6);
    // Good commands do not clear it; the hold pulls back to q_trip.
    for (int k = 0; k < 5; ++k) {
      JointState s = s1;
      auto gen = test::rng(static_cast<std::uint64_t>(50 + k));
      s.q = s1.q + test::random_vector(7, gen, 0.02);
      const std::uint64_t seq_before = r.c().effort.sample().seq;
      r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s);
      CHECK(r.c().effort.sample().seq == seq_before + 1);
      CHECK(r.c().tripped());
      const JointVector hold =
          gravity_from_energy(r.model, s.q) + 40.0 * (s1.q - s.q) - 4.0 * s.qdot;
      CHECK(test::max_abs_diff(r.out(), hold.cwiseMax(-r.c().limits()).cwiseMin(r.c().limits())) <
            1e-6);
    }
    // Re-activation clears the trip.
    r.rig.stop();
    r.rig.start();
    r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s1);
    CHECK_FALSE(r.c().tripped());
    CHECK(std::strlen(r.c().trip_reason()) == 0);
    CHECK(r.out() == effort_of({1, 1, 1, 1, 1, 1, 1}).tau);
  }
}

TEST_CASE("limits: deactivation publishes the hold effort once more") {
  Params p;
  p.set("hold_kd", std::vector<double>{3.0});
  PandaRig r(p);
  const JointState s = panda_state(6, r.model);
  r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s);
  const std::uint64_t seq = r.c().effort.sample().seq;
  r.rig.stop();
  CHECK(r.c().effort.sample().seq == seq + 1);
  CHECK(test::max_abs_diff(r.out(), gravity_from_energy(r.model, s.q) - 3.0 * s.qdot) < 1e-6);
  r.rig.start();  // (the rig stops it again at the end)
}

TEST_CASE("limits: a command older than command_timeout trips (the controller went quiet)") {
  Params p;
  p.set("command_timeout", 0.01);
  PandaRig r(p);
  const JointState s = panda_state(3, r.model);
  r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s);
  // No new command: stale after 10 ms (stamps of ticks 1..10 are within 10 ms).
  for (int k = 1; k <= 10; ++k) {
    r.rig.push(*r.state, s);
    r.rig.tick();
    CHECK_FALSE(r.c().tripped());
  }
  r.rig.push(*r.state, s);
  r.rig.tick();
  CHECK(r.c().tripped());
  CHECK(std::strcmp(r.c().trip_reason(), "command is stale (older than command_timeout)") == 0);
}

TEST_CASE("limits: waits with the hold effort until the first command") {
  Params p;
  PandaRig r(p);
  const JointState s = panda_state(4, r.model);
  r.rig.push(*r.state, s);
  REQUIRE_FALSE(r.rig.tick().faulted);
  CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kWaiting));
  CHECK_FALSE(r.c().tripped());
  // Default hold: hold_kp 0, hold_kd 5.
  CHECK(test::max_abs_diff(r.out(), gravity_from_energy(r.model, s.q) - 5.0 * s.qdot) < 1e-6);
}

TEST_CASE("limits: a non-finite state trips; the hold is then g at the last valid position") {
  Params p;
  PandaRig r(p);
  const JointState s = panda_state(5, r.model);
  r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s);
  JointState bad = s;
  bad.qdot[3] = kNaN;
  r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), bad);
  CHECK(r.c().tripped());
  CHECK(std::strcmp(r.c().trip_reason(), "state has the wrong size or is not finite") == 0);
  CHECK(test::max_abs_diff(r.out(), gravity_from_energy(r.model, s.q)) < 1e-6);
}

TEST_CASE("limits: without a model, effort_limit sets n and the hold is damping only") {
  Params p;
  p.set("effort_limit", std::vector<double>{2.0, 3.0});
  p.set("hold_kd", std::vector<double>{1.0, 2.0});
  test::Rig<Limits> rig(p);
  auto command = rig.feed<JointEffort>("command");
  auto state = rig.feed<JointState>("state");
  rig.start();
  JointState s(2);
  s.q << 0.1, 0.2;
  s.qdot << 0.5, -0.25;
  rig.push(*command, effort_of({5.0, -1.0}));
  rig.push(*state, s);
  rig.tick();
  CHECK(rig.component().effort.sample().value.tau == effort_of({2.0, -1.0}).tau);
  rig.push(*command, effort_of({kNaN, 0.0}));
  rig.push(*state, s);
  rig.tick();
  CHECK(rig.component().tripped());
  CHECK(rig.component().effort.sample().value.tau == effort_of({-0.5, 0.5}).tau);
}

TEST_CASE("limits: configuration errors") {
  CHECK_THROWS_WITH_AS(test::Rig<Limits>{Params()},
                       doctest::Contains("needs a 'model' or an 'effort_limit'"), ConfigError);
  Params p;
  p.set("model", test::model_path("rrp/rrp_dh.yaml"));
  p.set("effort_limit", std::vector<double>{1, 2});
  CHECK_THROWS_WITH_AS(test::Rig<Limits>{p},
                       doctest::Contains("'effort_limit' has 2 entries, the model 'rrp' has 3"),
                       ConfigError);
  p.set("effort_limit", std::vector<double>{1, 2, 3});
  p.set("hold_kd", std::vector<double>{1, 2});
  CHECK_THROWS_WITH_AS(test::Rig<Limits>{p},
                       doctest::Contains("'hold_kd' has 2 entries, expected 1 (every joint) or 3"),
                       ConfigError);
}

TEST_CASE("limits: an emergency stop holds from the next tick, whatever the command says") {
  PandaRig r(Params{});
  const JointState s = panda_state(5, r.model);
  r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s);
  CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kPassing));
  r.rig.graph().request_emergency_stop();       // from another thread, a signal, a DDS command
  r.step(effort_of({1, 1, 1, 1, 1, 1, 1}), s);  // one tick: the latency is one period at most
  CHECK(r.c().tripped());
  CHECK(std::strcmp(r.c().trip_reason(), "emergency stop") == 0);
  CHECK(r.status() == static_cast<std::int64_t>(ActuatorStatus::kTripped));
  // The documented hold: g(q) + hold_kd damping at the trip position, not the command.
  const JointVector hold = gravity_from_energy(r.model, s.q) - 5.0 * s.qdot;
  CHECK((r.out() - hold).cwiseAbs().maxCoeff() < 1e-6);
}
