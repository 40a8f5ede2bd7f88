#pragma once
/// @file spatial.hpp
/// Task-space value types: Pose, Twist and Wrench, each expressed in a frame
/// the connection documents (by default the world/base frame).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ganglion {

/// Position and orientation of a frame. The quaternion is kept unit-norm by
/// whoever writes it; identity orientation by default.
struct Pose {
  static constexpr const char* kTypeName = "Pose";

  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< origin (3), m
  Eigen::Quaterniond orientation =
      Eigen::Quaterniond::Identity();  ///< unit quaternion (w, x, y, z)

  /// Fields in a fixed order, for recorders and bridges (quaternion as x, y, z, w).
  template <class F>
  void visit_fields(F&& f) const {
    f("position", position);
    f("orientation", orientation.coeffs());
  }
};

/// Spatial velocity of a frame: linear velocity of its origin and angular
/// velocity, both expressed in the same frame.
struct Twist {
  static constexpr const char* kTypeName = "Twist";

  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< linear velocity (3), m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< angular velocity (3), rad/s

  /// Fields in a fixed order, for recorders and bridges.
  template <class F>
  void visit_fields(F&& f) const {
    f("linear", linear);
    f("angular", angular);
  }
};

/// Force and moment applied at a frame's origin, expressed in the same frame.
struct Wrench {
  static constexpr const char* kTypeName = "Wrench";

  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< force (3), N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< moment (3), N*m

  /// Fields in a fixed order, for recorders and bridges.
  template <class F>
  void visit_fields(F&& f) const {
    f("force", force);
    f("torque", torque);
  }
};

}  // namespace ganglion
