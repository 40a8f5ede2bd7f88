// Port types <-> DDS messages: stamps, outbound filling, inbound checks.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "robotics/math/constants.hpp"
#include "messages.hpp"
#include "support/alloc_counter.hpp"

using namespace ganglion;
using namespace ganglion::dds;
using ganglion::test::allocation_counting_available;
using ganglion::test::AllocationGuard;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A received JointState_ over caller-owned arrays.
struct Received {
  std::vector<double> position, velocity, effort;
  std::vector<std::string> names;
  std::vector<char*> name_ptrs;
  sensor_msgs_msg_dds__JointState_ msg{};

  const sensor_msgs_msg_dds__JointState_& get() {
    auto seq = [](auto& s, std::vector<double>& v) {
      s._buffer = v.data();
      s._length = s._maximum = static_cast<std::uint32_t>(v.size());
    };
    seq(msg.position, position);
    seq(msg.velocity, velocity);
    seq(msg.effort, effort);
    name_ptrs.clear();
    for (auto& n : names) name_ptrs.push_back(n.data());
    msg.name._buffer = name_ptrs.data();
    msg.name._length = msg.name._maximum = static_cast<std::uint32_t>(names.size());
    return msg;
  }
};

JointBounds bounds(int n) {
  JointBounds b;
  b.n = n;
  b.q_min.setConstant(n, -1.0);
  b.q_max.setConstant(n, 1.0);
  b.qdot_max.setConstant(n, 2.0);
  b.effort_max.setConstant(n, 10.0);
  return b;
}

}  // namespace

TEST_CASE("stamps convert to ROS 2 Time with nanosec in [0, 1e9)") {
  const auto t = to_time(1'500'000'007);
  CHECK(t.sec == 1);
  CHECK(t.nanosec == 500'000'007u);
  const auto neg = to_time(-1);  // floor division, as ROS 2's Time
  CHECK(neg.sec == -1);
  CHECK(neg.nanosec == 999'999'999u);
  for (std::int64_t ns : {0LL, 1LL, 999'999'999LL, 1'797'394'901'123'456'789LL, -2'500'000'000LL}) {
    CHECK(from_time(to_time(ns)) == ns);
  }
}

TEST_CASE("a JointState fills the message without allocating, with default joint names") {
  OutboundMessage<JointState> out({"shoulder"}, "base");
  JointState s(3);
  s.q << 0.1, 0.2, 0.3;
  s.qdot << -1, -2, -3;
  s.effort << 7, 8, 9;
  AllocationGuard guard;
  const auto& m = out.fill(s, 2'000'000'001);
  const auto allocations = guard.count();
  if (allocation_counting_available()) CHECK(allocations == 0);
  CHECK(m.header.stamp.sec == 2);
  CHECK(m.header.stamp.nanosec == 1u);
  CHECK(std::string(m.header.frame_id) == "base");
  REQUIRE(m.name._length == 3u);
  CHECK(std::string(m.name._buffer[0]) == "shoulder");
  CHECK(std::string(m.name._buffer[1]) == "joint_2");
  CHECK(std::string(m.name._buffer[2]) == "joint_3");
  REQUIRE(m.position._length == 3u);
  REQUIRE(m.velocity._length == 3u);
  REQUIRE(m.effort._length == 3u);
  for (int i = 0; i < 3; ++i) {
    CHECK(m.position._buffer[i] == s.q[i]);
    CHECK(m.velocity._buffer[i] == s.qdot[i]);
    CHECK(m.effort._buffer[i] == s.effort[i]);
  }
  CHECK_FALSE(m.position._release);
}

TEST_CASE("a JointEffort goes out as efforts only, and decodes back") {
  OutboundMessage<JointEffort> out({}, "");
  JointEffort e(2);
  e.tau << 1.5, -2.5;
  const auto& m = out.fill(e, 0);
  CHECK(m.position._length == 0u);
  CHECK(m.velocity._length == 0u);
  REQUIRE(m.effort._length == 2u);
  JointEffort back;
  CHECK(decode<JointEffort>(m, bounds(2), back) == Rejection::kNone);
  CHECK(back.tau == e.tau);
}

TEST_CASE("an inbound joint command is accepted within limits and refused otherwise") {
  JointCommand out(2);
  out.q << 9, 9;  // sentinel: must survive every refusal
  auto refused = [&](Received r, const JointBounds& b) {
    const Rejection why = decode<JointCommand>(r.get(), b, out);
    CHECK(out.q[0] == 9.0);
    return why;
  };
  const JointBounds b = bounds(2);
  Received ok{{0.5, -0.5}, {}, {}, {}, {}, {}};

  SUBCASE("non-finite entries") {
    CHECK(refused({{kNaN, 0.0}, {}, {}, {}, {}, {}}, b) == Rejection::kNonFinite);
    CHECK(refused({{0.0, 0.0}, {0.0, kInf}, {}, {}, {}, {}}, b) == Rejection::kNonFinite);
    CHECK(refused({{0.0, 0.0}, {}, {kNaN, 0.0}, {}, {}, {}}, b) == Rejection::kNonFinite);
  }
  SUBCASE("dimensions") {
    CHECK(refused({{0.5}, {}, {}, {}, {}, {}}, b) == Rejection::kDimension);
    CHECK(refused({{0.5, 0.1, 0.2}, {}, {}, {}, {}, {}}, b) == Rejection::kDimension);
    CHECK(refused({{}, {0.0, 0.0}, {}, {}, {}, {}}, b) == Rejection::kDimension);  // no positions
    CHECK(refused({{0.5, 0.1}, {0.0}, {}, {}, {}, {}}, b) == Rejection::kDimension);
    CHECK(refused({{0.5, 0.1}, {}, {}, {"a"}, {}, {}}, b) == Rejection::kDimension);
    // A wrong size is reported even when a value is also NaN.
    CHECK(refused({{kNaN}, {}, {}, {}, {}, {}}, b) == Rejection::kDimension);
  }
  SUBCASE("limits, including just outside") {
    CHECK(refused({{1.0 + 1e-12, 0.0}, {}, {}, {}, {}, {}}, b) == Rejection::kPositionLimit);
    CHECK(refused({{0.0, -1.5}, {}, {}, {}, {}, {}}, b) == Rejection::kPositionLimit);
    CHECK(refused({{0.0, 0.0}, {0.0, -2.1}, {}, {}, {}, {}}, b) == Rejection::kVelocityLimit);
    CHECK(refused({{0.0, 0.0}, {}, {10.5, 0.0}, {}, {}, {}}, b) == Rejection::kEffortLimit);
  }
  SUBCASE("names must be the configured ones, in order") {
    JointBounds named = b;
    named.names = {"a", "b"};
    CHECK(refused({{0.5, 0.5}, {}, {}, {"b", "a"}, {}, {}}, named) == Rejection::kNames);
    Received r{{0.5, -0.5}, {}, {}, {"a", "b"}, {}, {}};
    CHECK(decode<JointCommand>(r.get(), named, out) == Rejection::kNone);
  }
  SUBCASE("accepted: limits inclusive, missing velocity and effort are zero") {
    Received edge{{1.0, -1.0}, {}, {-10.0, 10.0}, {}, {}, {}};
    CHECK(decode<JointCommand>(edge.get(), b, out) == Rejection::kNone);
    CHECK(out.q[0] == 1.0);
    CHECK(out.q[1] == -1.0);
    CHECK(out.qdot.size() == 2);
    CHECK(out.qdot.isZero());
    CHECK(out.qddot.isZero());
    CHECK(out.effort[1] == 10.0);
    AllocationGuard guard;
    const Rejection r = decode<JointCommand>(ok.get(), b, out);
    const auto allocations = guard.count();
    CHECK(r == Rejection::kNone);
    if (allocation_counting_available()) CHECK(allocations == 0);
    CHECK(out.q[0] == 0.5);
  }
}

TEST_CASE("a JointState round-trips through its message") {
  OutboundMessage<JointState> out({}, "");
  JointState s(7);
  for (int i = 0; i < 7; ++i) {
    s.q[i] = 0.1 * i - 0.3;
    s.qdot[i] = -0.05 * i;
    s.effort[i] = 0.5 * i;
  }
  JointBounds b = bounds(7);
  JointState back;
  REQUIRE(decode<JointState>(out.fill(s, 5), b, back) == Rejection::kNone);
  CHECK(back.q == s.q);
  CHECK(back.qdot == s.qdot);
  CHECK(back.effort == s.effort);
}

TEST_CASE("spatial messages: finite entries, unit quaternion") {
  geometry_msgs_msg_dds__PoseStamped_ m{};
  m.pose.position = {1, 2, 3};
  m.pose.orientation = {0, 0, std::sin(0.5), std::cos(0.5)};
  Pose p;
  CHECK(decode(m, p) == Rejection::kNone);
  CHECK(p.position.z() == 3.0);
  CHECK(p.orientation.z() == doctest::Approx(std::sin(0.5)));
  m.pose.orientation = {0, 0, 0, 1.01};
  CHECK(decode(m, p) == Rejection::kNotUnit);
  m.pose.orientation = {0, 0, 0, 1.0};
  m.pose.position.x = kNaN;
  CHECK(decode(m, p) == Rejection::kNonFinite);

  geometry_msgs_msg_dds__WrenchStamped_ w{};
  w.wrench.torque.y = kInf;
  Wrench wr;
  CHECK(decode(w, wr) == Rejection::kNonFinite);
  w.wrench.torque.y = 4;
  CHECK(decode(w, wr) == Rejection::kNone);
  CHECK(wr.torque.y() == 4.0);

  OutboundMessage<Twist> out({}, "tool");
  Twist t;
  t.linear = {1, 2, 3};
  t.angular = {4, 5, 6};
  Twist back;
  CHECK(decode(out.fill(t, 0), back) == Rejection::kNone);
  CHECK(back.linear == t.linear);
  CHECK(back.angular == t.angular);
}
