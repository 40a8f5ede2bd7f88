#pragma once
/// @file joint_setpoint.hpp
/// The set-point a joint-space controller tracks, chosen every tick from its
/// reference input: the reference itself while it is fresh; otherwise a hold
/// of the measured position. Shared by every joint controller so that they
/// all behave the same way when a reference is missing, late or bad.

#include <cstdint>

#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// The spec of `reference_timeout` (s, default 0: a reference never goes stale).
param::Builder reference_timeout_param();

/// Checks a measured joint state of n joints: returns false after
/// owner.fault() ("state has the wrong number of joints", "state is not
/// finite") if it is not n positions and n velocities, all finite.
/// Real-time safe.
bool check_joint_state(Component& owner, const JointState& state, int n) noexcept;

/// The set-point of a joint controller. Real-time safe after configure().
///
/// Each tick read() chooses, in this order:
///  1. a reference that has arrived and is fresh (its sample stamp at most
///     `timeout` old, or any age when the timeout is 0): the set-point is the
///     reference (q, qdot, qddot, effort);
///  2. otherwise (no reference yet, or the last one went stale because its
///     source fell silent): hold the position measured at the first such
///     tick, with zero velocity, acceleration and feed-forward effort, until
///     a fresh reference arrives.
/// A state or reference of the wrong size, or with a non-finite entry, is a
/// fault of the owner.
class JointSetpoint {
 public:
  /// Sizes the set-point for n joints; `timeout_ns` > 0 makes a reference
  /// older than that stale (configure time).
  void configure(int n, std::int64_t timeout_ns = 0);
  /// Forgets the held position (on activate).
  void reset() {
    holding_ = false;
    stale_ = false;
  }

  /// Reads `state` and `reference` at `tick`. Returns false after
  /// owner.fault() on a bad state or reference (see the class comment).
  /// The caller must have checked state.has_value().
  bool read(Component& owner, const Tick& tick, const Input<JointState>& state,
            const Input<JointCommand>& reference) noexcept;

  /// The desired joint trajectory point of this tick (n).
  const JointCommand& setpoint() const { return setpoint_; }
  /// True while the measured position is held (no fresh reference).
  bool holding() const { return holding_; }
  /// True while a reference has arrived but is older than the timeout.
  bool stale() const { return stale_; }
  /// Number of joints n.
  int size() const { return setpoint_.size(); }

 private:
  JointCommand setpoint_;
  std::int64_t timeout_ns_ = 0;  // reference_timeout, ns (0: never stale)
  bool holding_ = false;
  bool stale_ = false;
};

}  // namespace ganglion::components
