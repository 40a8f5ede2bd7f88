#pragma once
/// @file input_parameter.hpp
/// What the jerk-limited generator is asked: current state, target state,
/// per-DoF limits and options, for N DoFs (compile-time N, or Eigen::Dynamic
/// with a run-time count up to kMaxJoints). Fixed-capacity storage: copying
/// an InputParameter never allocates.

#include <Eigen/Core>
#include <optional>

#include "robotics/trajectory/result.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Vector of one value per DoF: size N, or run-time size <= kMaxJoints with
/// inline storage when N is Eigen::Dynamic.
template <int N>
using DofVector =
    Eigen::Matrix<double, N, 1, Eigen::ColMajor, (N == Eigen::Dynamic ? kMaxJoints : N), 1>;

/// Input of JerkLimitedOtg<N>. Units per DoF: unit (rad or m), unit/s,
/// unit/s^2, unit/s^3. All vectors have size dofs().
template <int N = Eigen::Dynamic>
struct InputParameter {
  using Vector = DofVector<N>;

  ControlInterface control_interface = ControlInterface::kPosition;  ///< position or velocity
  Synchronization synchronization = Synchronization::kTime;          ///< time, phase or none

  Vector current_position;      ///< p0 (n), unit
  Vector current_velocity;      ///< v0 (n), unit/s
  Vector current_acceleration;  ///< a0 (n), unit/s^2
  Vector target_position;       ///< pf (n), unit; ignored by the velocity interface
  Vector target_velocity;       ///< vf (n), unit/s
  Vector target_acceleration;   ///< af (n), unit/s^2

  Vector max_velocity;                     ///< vmax (n) > 0, unit/s
  Vector max_acceleration;                 ///< amax (n) > 0, unit/s^2
  Vector max_jerk;                         ///< jmax (n) > 0, unit/s^3
  std::optional<Vector> min_velocity;      ///< vmin (n) < 0, unit/s; default -vmax
  std::optional<Vector> min_acceleration;  ///< amin (n) < 0, unit/s^2; default -amax

  double minimum_duration = 0.0;  ///< the trajectory lasts at least this long, s

  /// dofs DoFs (must equal N when N is fixed), all states zero, all limits zero
  /// (so they must be set before use).
  explicit InputParameter(int dofs = (N == Eigen::Dynamic ? 0 : N)) { resize(dofs); }

  /// Sets the number of DoFs and zeroes everything. Never allocates.
  void resize(int dofs) {
    for (Vector* v :
         {&current_position, &current_velocity, &current_acceleration, &target_position,
          &target_velocity, &target_acceleration, &max_velocity, &max_acceleration, &max_jerk}) {
      v->setZero(dofs);
    }
    min_velocity.reset();
    min_acceleration.reset();
  }

  /// Number of DoFs.
  int dofs() const { return static_cast<int>(current_position.size()); }

  bool operator==(const InputParameter& o) const {
    auto eq = [](const Vector& a, const Vector& b) { return a.size() == b.size() && a == b; };
    auto eq_opt = [&](const std::optional<Vector>& a, const std::optional<Vector>& b) {
      return a.has_value() == b.has_value() && (!a || eq(*a, *b));
    };
    return control_interface == o.control_interface && synchronization == o.synchronization &&
           eq(current_position, o.current_position) && eq(current_velocity, o.current_velocity) &&
           eq(current_acceleration, o.current_acceleration) &&
           eq(target_position, o.target_position) && eq(target_velocity, o.target_velocity) &&
           eq(target_acceleration, o.target_acceleration) && eq(max_velocity, o.max_velocity) &&
           eq(max_acceleration, o.max_acceleration) && eq(max_jerk, o.max_jerk) &&
           eq_opt(min_velocity, o.min_velocity) && eq_opt(min_acceleration, o.min_acceleration) &&
           minimum_duration == o.minimum_duration;
  }
  bool operator!=(const InputParameter& o) const { return !(*this == o); }
};

}  // namespace ganglion
