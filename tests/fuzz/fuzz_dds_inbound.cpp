// libFuzzer target: the DDS bridge's inbound validation (plugins/dds/messages.hpp) on random
// messages of every inbound type and random bounds, as a hostile or broken publisher could send
// them. Beyond "no crash, no sanitizer report", the property every accepted message must have:
// sizes n, every entry finite, positions within [q_min, q_max], |velocity| <= qdot_max,
// |effort| <= effort_max, a unit quaternion. A violation aborts (a finding).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "messages.hpp"

namespace {

using namespace ganglion;
using namespace ganglion::dds;

void require(bool property) {
  if (!property) std::abort();
}

/// A double that is often special: NaN, +-inf, huge, tiny, a limit's neighbourhood.
double any_double(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
      return std::nan("");
    case 1:
      return in.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return in.ConsumeBool() ? 1e308 : -1e308;
    default:
      return in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
  }
}

/// A sequence of doubles, whose declared length may disagree with what it holds.
struct Doubles {
  std::vector<double> values;
  dds_sequence_double seq{};
  void fill(FuzzedDataProvider& in) {
    values.resize(in.ConsumeIntegralInRange<std::size_t>(0, kMaxJoints + 2));
    for (double& v : values) v = any_double(in);
    seq._buffer = values.data();
    seq._length = static_cast<std::uint32_t>(values.size());
    seq._maximum = seq._length;
  }
};

struct Names {
  std::vector<std::string> strings;
  std::vector<char*> pointers;
  dds_sequence_string seq{};
  void fill(FuzzedDataProvider& in) {
    strings.resize(in.ConsumeIntegralInRange<std::size_t>(0, kMaxJoints + 2));
    for (auto& s : strings) s = in.ConsumeRandomLengthString(12);
    pointers.clear();
    for (auto& s : strings) pointers.push_back(s.data());
    seq._buffer = pointers.data();
    seq._length = static_cast<std::uint32_t>(pointers.size());
    seq._maximum = seq._length;
  }
};

JointBounds any_bounds(FuzzedDataProvider& in) {
  JointBounds b;
  b.n = in.ConsumeIntegralInRange<int>(1, kMaxJoints);
  if (in.ConsumeBool()) {
    for (int i = 0; i < b.n; ++i) b.names.push_back("j" + std::to_string(i));
  }
  b.q_min.resize(b.n);
  b.q_max.resize(b.n);
  b.qdot_max.resize(b.n);
  b.effort_max.resize(b.n);
  for (int i = 0; i < b.n; ++i) {
    const double lo = in.ConsumeFloatingPointInRange<double>(-5.0, 0.0);
    b.q_min[i] = in.ConsumeBool() ? -INFINITY : lo;
    b.q_max[i] = in.ConsumeBool() ? INFINITY : lo + in.ConsumeFloatingPointInRange<double>(0, 5);
    b.qdot_max[i] = in.ConsumeBool() ? INFINITY : in.ConsumeFloatingPointInRange<double>(0, 5);
    b.effort_max[i] = in.ConsumeBool() ? INFINITY : in.ConsumeFloatingPointInRange<double>(0, 5);
  }
  return b;
}

void check_joints(const JointVector& v, const JointBounds& b, const JointVector* lo,
                  const JointVector* hi, const JointVector* abs_max) {
  require(v.size() == b.n);
  for (int i = 0; i < b.n; ++i) {
    require(std::isfinite(v[i]));
    if (lo != nullptr) require(v[i] >= (*lo)[i] && v[i] <= (*hi)[i]);
    if (abs_max != nullptr) require(std::abs(v[i]) <= (*abs_max)[i]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const JointBounds b = any_bounds(in);
  Names names;
  Doubles position, velocity, effort;
  names.fill(in);
  position.fill(in);
  velocity.fill(in);
  effort.fill(in);
  sensor_msgs_msg_dds__JointState_ joint{};
  joint.name = names.seq;
  joint.position = position.seq;
  joint.velocity = velocity.seq;
  joint.effort = effort.seq;

  JointState state;
  if (decode(joint, b, state) == Rejection::kNone) {
    check_joints(state.q, b, &b.q_min, &b.q_max, nullptr);
    check_joints(state.qdot, b, nullptr, nullptr, &b.qdot_max);
  }
  JointCommand command;
  if (decode(joint, b, command) == Rejection::kNone) {
    check_joints(command.q, b, &b.q_min, &b.q_max, nullptr);
    check_joints(command.qdot, b, nullptr, nullptr, &b.qdot_max);
    check_joints(command.effort, b, nullptr, nullptr, &b.effort_max);
  }
  JointEffort joint_effort;
  if (decode(joint, b, joint_effort) == Rejection::kNone) {
    check_joints(joint_effort.tau, b, nullptr, nullptr, &b.effort_max);
  }

  geometry_msgs_msg_dds__PoseStamped_ pose{};
  pose.pose.position = {any_double(in), any_double(in), any_double(in)};
  pose.pose.orientation = {any_double(in), any_double(in), any_double(in), any_double(in)};
  Pose p;
  if (decode(pose, p) == Rejection::kNone) {
    require(p.position.allFinite() && std::abs(p.orientation.norm() - 1.0) < 1e-12);
  }
  geometry_msgs_msg_dds__TwistStamped_ twist{};
  twist.twist.linear = {any_double(in), any_double(in), any_double(in)};
  twist.twist.angular = {any_double(in), any_double(in), any_double(in)};
  Twist t;
  if (decode(twist, t) == Rejection::kNone) require(t.linear.allFinite() && t.angular.allFinite());
  geometry_msgs_msg_dds__WrenchStamped_ wrench{};
  wrench.wrench.force = {any_double(in), any_double(in), any_double(in)};
  wrench.wrench.torque = {any_double(in), any_double(in), any_double(in)};
  Wrench w;
  if (decode(wrench, w) == Rejection::kNone) require(w.force.allFinite() && w.torque.allFinite());
  return 0;
}
