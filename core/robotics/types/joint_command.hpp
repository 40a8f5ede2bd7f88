#pragma once
/// @file joint_command.hpp
/// Joint-space references sent from planners to controllers.

#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// A joint-space reference: desired positions, velocities, accelerations and
/// a feed-forward effort, for n joints. Controllers use the parts their law
/// needs; a planner fills all of them (zero where it has nothing to say).
struct JointCommand {
  static constexpr const char* kTypeName = "JointCommand";

  JointVector q;       ///< desired joint positions (n), rad or m
  JointVector qdot;    ///< desired joint velocities (n), rad/s or m/s
  JointVector qddot;   ///< desired joint accelerations (n), rad/s^2 or m/s^2
  JointVector effort;  ///< feed-forward joint efforts (n), N*m or N

  JointCommand() = default;
  /// n joints, all values zero.
  explicit JointCommand(int n) { set_zero(n); }

  /// Number of joints.
  int size() const { return static_cast<int>(q.size()); }
  /// Resizes all four vectors to n joints and zeroes them (never allocates).
  void set_zero(int n) {
    q.setZero(n);
    qdot.setZero(n);
    qddot.setZero(n);
    effort.setZero(n);
  }

  /// Fields in a fixed order, for recorders and bridges.
  template <class F>
  void visit_fields(F&& f) const {
    f("q", q);
    f("qdot", qdot);
    f("qddot", qddot);
    f("effort", effort);
  }
};

/// Joint efforts commanded to actuators: torques for revolute joints (N*m),
/// forces for prismatic joints (N). A type of its own so that a velocity
/// vector can never be wired into an effort input by mistake.
struct JointEffort {
  static constexpr const char* kTypeName = "JointEffort";

  JointVector tau;  ///< commanded joint efforts (n), N*m or N

  JointEffort() = default;
  /// n joints, all efforts zero.
  explicit JointEffort(int n) : tau(JointVector::Zero(n)) {}

  /// Number of joints.
  int size() const { return static_cast<int>(tau.size()); }

  /// Fields in a fixed order, for recorders and bridges.
  template <class F>
  void visit_fields(F&& f) const {
    f("tau", tau);
  }
};

}  // namespace ganglion
