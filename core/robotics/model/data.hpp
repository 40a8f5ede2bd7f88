#pragma once
/// @file data.hpp
/// The workspace every algorithm writes into, sized once from a Model so that
/// no algorithm call allocates. One Data per thread; it is not shared.
///
/// One order for all 6-vectors of the library: (linear; angular), as in
/// Pinocchio's Motion and Force. It holds for twists and spatial velocities
/// (m/s; rad/s), accelerations (m/s^2; rad/s^2), wrenches and spatial forces
/// (N; N*m), task-space vectors, the rows of Jacobians, and the row and column
/// blocks of spatial inertias and transforms. Featherstone ("Rigid Body Dynamics
/// Algorithms"), cited throughout robotics/dynamics/, writes them (angular;
/// linear); his formulas appear there with the two halves of each vector, and
/// the blocks of each 6x6 matrix, swapped.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// A spatial vector (6): a spatial velocity, acceleration or force.
using Spatial = Eigen::Matrix<double, 6, 1>;
/// Spatial vectors of every body, one per column (6 x nq).
using SpatialColumns = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// A 6x6 spatial matrix: a spatial inertia (kg | kg*m ; kg*m | kg*m^2) or a transform.
using SpatialMatrix = Eigen::Matrix<double, 6, 6>;

/// A 6 x n Jacobian, inline storage (n <= kMaxJoints).
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

/// Results and scratch space of the kinematics and dynamics algorithms for one Model.
/// Fields are written by the function named in their comment; read them after it ran.
struct Data {
  /// Sizes every field for `model` (allocates; do it at configuration time).
  explicit Data(const Model& model);

  /// forward_kinematics: pose of body i in the base (nq), m
  std::vector<Eigen::Isometry3d> body_pose;
  /// forward_kinematics: pose of frame k in the base (nframes), m
  std::vector<Eigen::Isometry3d> frame_pose;
  /// forward_kinematics: joint axis i in base coordinates (3 x nq), unit
  Eigen::Matrix3Xd axis_world;

  /// frame_jdot_qdot: angular velocity of body i, base axes (3 x nq), rad/s
  Eigen::Matrix3Xd body_omega;
  /// frame_jdot_qdot: velocity of body i's origin (3 x nq), m/s
  Eigen::Matrix3Xd body_velocity;
  /// frame_jdot_qdot: angular acceleration at qddot = 0 (3 x nq), rad/s^2
  Eigen::Matrix3Xd body_alpha;
  /// frame_jdot_qdot: origin acceleration at qddot = 0 (3 x nq), m/s^2
  Eigen::Matrix3Xd body_accel;

  /// frame_jacobian: geometric Jacobian (6 x nq), m/rad or m/m; rad/rad
  Jacobian J;
  /// analytical_jacobian: [I 0; 0 T(phi)^-1] J (6 x nq)
  Jacobian J_analytic;
  /// frame_jdot_qdot: J qdot of the frame (6), m/s; rad/s
  Eigen::Matrix<double, 6, 1> twist;
  /// frame_jdot_qdot: Jdot qdot of the frame (6), m/s^2; rad/s^2
  Eigen::Matrix<double, 6, 1> jdot_qdot;

  // Dynamics (robotics/dynamics/). Spatial quantities are in body coordinates
  // about the body origin unless a comment says base axes.
  /// update_joint_transforms: rotation of body i in its parent (nq x 3x3)
  std::vector<Eigen::Matrix3d> joint_rotation;
  /// update_joint_transforms: body i's origin in its parent (3 x nq), m
  Eigen::Matrix3Xd joint_translation;
  /// constant: inertia of body i about its origin (nq x 6x6)
  std::vector<SpatialMatrix> body_spatial_inertia;
  /// rnea, aba, kinetic_energy: spatial velocity of body i (6 x nq), m/s; rad/s
  SpatialColumns body_v;
  /// rnea, aba: spatial acceleration incl. -gravity (6 x nq), m/s^2; rad/s^2
  SpatialColumns body_a;
  /// rnea: net joint wrench transmitted into body i (6 x nq), N; N*m
  SpatialColumns body_f;
  /// crba: mass of subtree i (nq), kg
  JointVector composite_mass;
  /// crba: its first moment m c about body i's origin (3 x nq), kg*m
  Eigen::Matrix3Xd composite_moment;
  /// crba: its rotational inertia about body i's origin (nq x 3x3), kg*m^2
  std::vector<Eigen::Matrix3d> composite_rotational;
  /// aba: articulated inertia of subtree i (nq x 6x6)
  std::vector<SpatialMatrix> composite_inertia;
  /// aba: I^A_i S_i (6 x nq)
  SpatialColumns aba_U;
  /// aba: velocity-product acceleration v_i x S_i qdot_i (6 x nq)
  SpatialColumns aba_c;
  /// aba: articulated bias force (6 x nq)
  SpatialColumns aba_pA;
  /// aba: S_i^T I^A_i S_i + rotor term (nq), kg*m^2 or kg
  JointVector aba_D;
  /// aba: tau_i - S_i^T p^A_i (nq), N*m or N
  JointVector aba_u;

  /// coriolis_matrix: motion subspace of joint i, base axes (6 x nq)
  SpatialColumns world_S;
  /// coriolis_matrix: its rate v_i x S_i (6 x nq)
  SpatialColumns world_Sdot;
  /// coriolis_matrix: spatial velocity of body i, base axes (6 x nq)
  SpatialColumns world_v;
  /// coriolis_matrix: C(q, qdot) (nq x nq), N*m*s/rad or N*s/m
  JointMatrix C;

  /// joint_friction: friction efforts (nq), N*m or N
  JointVector tau_friction;
  /// rnea, gravity, nonlinear_effects, ...: joint efforts (nq), N*m or N
  JointVector tau;
  /// aba, forward_dynamics_cholesky: joint accelerations (nq), rad/s^2 or m/s^2
  JointVector qddot;
  /// crba: joint-space mass matrix, both triangles (nq x nq), kg*m^2 / kg*m / kg
  JointMatrix M;
  /// mass_matrix_inverse: M^-1 (nq x nq), 1/(kg*m^2) ...
  JointMatrix M_inv;
  /// forward_dynamics_cholesky: Cholesky factor of M
  Eigen::LLT<JointMatrix> M_llt;

  /// solve_ik: the solution (nq), rad or m
  JointVector ik_q;
  /// ik_step: the step taken (nq), rad or m
  JointVector ik_dq;
  /// solve_ik: best iterate across restarts (nq), rad or m
  JointVector ik_best_q;
};

/// Throws std::invalid_argument unless `data` was sized for `model` (same
/// joint and frame counts), naming both: "model 'panda': data has 3 joints and
/// 5 frames, the model 7 joints and 10 frames". For configure() time; the
/// algorithms only debug-assert.
void check_data(const Model& model, const Data& data);

}  // namespace ganglion
