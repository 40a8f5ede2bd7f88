#pragma once
/// @file output_parameter.hpp
/// What the jerk-limited generator returns each cycle.

#include "robotics/trajectory/input_parameter.hpp"
#include "robotics/trajectory/trajectory.hpp"

namespace ganglion {

/// Output of JerkLimitedOtg<N>::update(): the state one cycle ahead and the
/// trajectory it was sampled from. Fixed-capacity storage.
template <int N = Eigen::Dynamic>
struct OutputParameter {
  using Vector = DofVector<N>;

  Vector new_position;           ///< p (n) at `time`, unit
  Vector new_velocity;           ///< v (n), unit/s
  Vector new_acceleration;       ///< a (n), unit/s^2
  Vector new_jerk;               ///< j (n), unit/s^3
  double time = 0.0;             ///< time since the current trajectory was planned, s
  bool new_calculation = false;  ///< true if this update re-planned
  Trajectory<N> trajectory;      ///< the trajectory being followed

  /// Copies the new state into the input's current state, so the next
  /// update() continues from it.
  void pass_to_input(InputParameter<N>& in) const {
    in.current_position = new_position;
    in.current_velocity = new_velocity;
    in.current_acceleration = new_acceleration;
  }
};

}  // namespace ganglion
