#pragma once
/// @file trajectory.hpp
/// A planned jerk-limited trajectory of N DoFs, to be sampled at any time.

#include <array>

#include "robotics/trajectory/axis_planner.hpp"
#include "robotics/trajectory/input_parameter.hpp"

namespace ganglion {

/// The result of JerkLimitedOtg<N>::calculate(): one AxisPlan per DoF and
/// the common duration. Fixed-capacity storage, never allocates.
template <int N = Eigen::Dynamic>
class Trajectory {
 public:
  using Vector = DofVector<N>;
  static constexpr int kCapacity = N == Eigen::Dynamic ? kMaxJoints : N;

  /// Duration (s): when every DoF has reached its target. With
  /// Synchronization::kNone, the slowest DoF's duration.
  double duration() const { return duration_; }
  /// Number of DoFs.
  int dofs() const { return dofs_; }

  /// Positions, velocities, accelerations (n each, units per DoF) at time t
  /// (s) since the trajectory's start. Before 0 the start state is held;
  /// after a DoF's end its final state continues with zero jerk. Never
  /// allocates.
  void at_time(double t, Vector& p, Vector& v, Vector& a) const {
    p.resize(dofs_);
    v.resize(dofs_);
    a.resize(dofs_);
    for (int i = 0; i < dofs_; ++i) {
      const ScalarSample s = sample_axis(axes_.data(), i, t);
      p[i] = s.position;
      v[i] = s.velocity;
      a[i] = s.acceleration;
    }
  }
  /// As at_time(t, p, v, a), also writing the jerk (n), unit/s^3.
  void at_time(double t, Vector& p, Vector& v, Vector& a, Vector& j) const {
    at_time(t, p, v, a);
    j.resize(dofs_);
    for (int i = 0; i < dofs_; ++i) j[i] = sample_axis(axes_.data(), i, t).jerk;
  }
  /// State of DoF i at time t (s).
  ScalarSample at_time(int i, double t) const { return sample_axis(axes_.data(), i, t); }

  /// Plan of DoF i (its profiles, or its phase-synchronisation reference).
  const AxisPlan& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
  /// True when DoF i is a scaled copy of another DoF (phase synchronisation).
  bool phase_synchronized(int i) const { return axis(i).reference >= 0; }

 private:
  template <int M>
  friend class JerkLimitedOtg;

  std::array<AxisPlan, kCapacity> axes_{};
  double duration_ = 0.0;
  int dofs_ = 0;
};

}  // namespace ganglion
