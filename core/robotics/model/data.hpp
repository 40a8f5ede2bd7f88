#pragma once
/// @file data.hpp
/// The workspace every algorithm writes into, sized once from a Model so that
/// no algorithm call allocates. One Data per thread; it is not shared.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// A 6 x n Jacobian, rows (linear; angular), inline storage (n <= kMaxJoints).
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

/// Results and scratch space of the kinematics algorithms for one Model.
/// Fields are written by the function named in their comment; read them after it ran.
struct Data {
  /// Sizes every field for `model` (allocates; do it at configuration time).
  explicit Data(const Model& model);

  std::vector<Eigen::Isometry3d>
      body_pose;  ///< forward_kinematics: pose of body i in the base (nq), m
  std::vector<Eigen::Isometry3d>
      frame_pose;  ///< forward_kinematics: pose of frame k in the base (nframes), m
  Eigen::Matrix3Xd
      axis_world;  ///< forward_kinematics: joint axis i in base coordinates (3 x nq), unit

  Eigen::Matrix3Xd
      body_omega;  ///< frame_jdot_qdot: angular velocity of body i, base axes (3 x nq), rad/s
  Eigen::Matrix3Xd body_velocity;  ///< frame_jdot_qdot: velocity of body i's origin (3 x nq), m/s
  Eigen::Matrix3Xd
      body_alpha;  ///< frame_jdot_qdot: angular acceleration at qddot = 0 (3 x nq), rad/s^2
  Eigen::Matrix3Xd
      body_accel;  ///< frame_jdot_qdot: origin acceleration at qddot = 0 (3 x nq), m/s^2

  Jacobian J;           ///< frame_jacobian: geometric Jacobian (6 x nq), m/rad or m/m; rad/rad
  Jacobian J_analytic;  ///< analytical_jacobian: [I 0; 0 T(phi)^-1] J (6 x nq)
  Eigen::Matrix<double, 6, 1> twist;  ///< frame_jdot_qdot: J qdot of the frame (6), m/s; rad/s
  Eigen::Matrix<double, 6, 1>
      jdot_qdot;  ///< frame_jdot_qdot: Jdot qdot of the frame (6), m/s^2; rad/s^2

  JointVector ik_q;       ///< solve_ik: the solution (nq), rad or m
  JointVector ik_dq;      ///< ik_step: the step taken (nq), rad or m
  JointVector ik_best_q;  ///< solve_ik: best iterate across restarts (nq), rad or m
};

/// Throws std::invalid_argument unless `data` was sized for `model` (same
/// joint and frame counts), naming both: "model 'panda': data has 3 joints and
/// 5 frames, the model 7 joints and 10 frames". For configure() time; the
/// algorithms only debug-assert.
void check_data(const Model& model, const Data& data);

}  // namespace ganglion
