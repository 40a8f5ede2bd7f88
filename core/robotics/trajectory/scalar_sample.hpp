#pragma once
/// @file scalar_sample.hpp
/// The kinematic state of one axis at one instant, as every 1-D trajectory
/// in this folder returns it.

namespace ganglion {

/// Position and its first three time derivatives for one axis. Units follow
/// the axis: rad (rad/s, rad/s^2, rad/s^3) for revolute, m (m/s, ...) for
/// prismatic or Cartesian coordinates.
struct ScalarSample {
  double position = 0.0;      ///< q, rad or m
  double velocity = 0.0;      ///< dq/dt, rad/s or m/s
  double acceleration = 0.0;  ///< d2q/dt2, rad/s^2 or m/s^2
  double jerk = 0.0;          ///< d3q/dt3, rad/s^3 or m/s^3
};

}  // namespace ganglion
