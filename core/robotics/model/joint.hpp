#pragma once
/// @file joint.hpp
/// One actuated joint of a kinematic tree: its type, axis, limits and drive.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robotics/math/constants.hpp"

namespace ganglion {

/// Joint types with one degree of freedom. Fixed joints are not joints of the
/// Model: loaders merge the child link into its parent body and keep it as a Frame.
enum class JointType {
  kRevolute,   ///< rotation about the axis, q in rad
  kPrismatic,  ///< translation along the axis, q in m
};

/// Limits of one joint; infinity where the source gives none.
/// Units: rad, rad/s, rad/s^2, rad/s^3, N*m for revolute; m, m/s, m/s^2, m/s^3, N for prismatic.
struct JointLimits {
  double position_min = -kInf;  ///< lower position limit
  double position_max = kInf;   ///< upper position limit
  double velocity = kInf;       ///< |qdot| bound
  double acceleration = kInf;   ///< |qddot| bound
  double jerk = kInf;           ///< |qdddot| bound
  double effort = kInf;         ///< |tau| bound at the joint (after the gear)
};

/// Drive-train parameters of one joint, for dynamics (the RRP course report's
/// Newton-Euler with motors, sec. 4; Siciliano et al. 2009, ch. 7: tau includes
/// k_r^2 I_m qddot, F_v qdot and F_s sign(qdot)).
struct JointDrive {
  double rotor_inertia = 0.0;     ///< motor rotor inertia about its axis, kg*m^2 (motor side)
  double gear_ratio = 1.0;        ///< k_r = motor speed / joint speed, dimensionless
  double viscous_friction = 0.0;  ///< F_v, N*m*s/rad or N*s/m (joint side)
  double coulomb_friction = 0.0;  ///< F_s, N*m or N (joint side)
  /// Sigmoid friction of Gaz et al. 2019 (the Panda's identified model, joint side):
  /// A / (1 + exp(-alpha (qdot + s))) - A / (1 + exp(-alpha s)); A = 0 disables it.
  double sigmoid_amplitude = 0.0;  ///< A, N*m or N
  double sigmoid_offset = 0.0;     ///< s, rad/s or m/s
  double sigmoid_steepness = 0.0;  ///< alpha, s/rad or s/m
};

/// One joint of the tree. It moves body `index` (same index as the joint)
/// relative to body `parent` (-1: the base). The pose of the body in its
/// parent's frame is placement * motion(q): the joint frame is fixed to the
/// parent and the body frame coincides with the joint frame at q = 0.
struct Joint {
  /// unique joint name
  std::string name;
  /// revolute or prismatic
  JointType type = JointType::kRevolute;
  /// parent body index, -1 for the base
  int parent = -1;
  /// joint frame in the parent body frame
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  /// unit axis in the joint frame (3)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// position, velocity, ... bounds
  JointLimits limits;
  /// rotor, gear and friction
  JointDrive drive;
};

}  // namespace ganglion
