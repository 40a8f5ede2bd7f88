#pragma once
/// @file joint_state.hpp
/// Measured or simulated state of a set of joints.

#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Joint positions, velocities and efforts of n joints (n <= kMaxJoints).
/// All three vectors have the same size; revolute joints use rad, rad/s, N*m,
/// prismatic joints m, m/s, N.
struct JointState {
  static constexpr const char* kTypeName = "JointState";

  JointVector q;       ///< joint positions (n), rad or m
  JointVector qdot;    ///< joint velocities (n), rad/s or m/s
  JointVector effort;  ///< measured joint efforts (n), N*m or N

  JointState() = default;
  /// n joints, all values zero.
  explicit JointState(int n)
      : q(JointVector::Zero(n)), qdot(JointVector::Zero(n)), effort(JointVector::Zero(n)) {}

  /// Number of joints.
  int size() const { return static_cast<int>(q.size()); }
  /// Resizes all three vectors to n joints and zeroes them (never allocates).
  void set_zero(int n) {
    q.setZero(n);
    qdot.setZero(n);
    effort.setZero(n);
  }

  /// Fields in a fixed order, for recorders and bridges.
  template <class F>
  void visit_fields(F&& f) const {
    f("q", q);
    f("qdot", qdot);
    f("effort", effort);
  }
};

}  // namespace ganglion
