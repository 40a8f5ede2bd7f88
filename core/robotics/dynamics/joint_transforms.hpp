#pragma once
/// @file joint_transforms.hpp
/// The pose of every body in its parent's frame, the first step of each
/// dynamics sweep (RNEA, CRBA, ABA work in body coordinates).
///
/// For body i: ^{p}T_i = X_i M_i(q_i) with X_i the constant joint placement and
/// M_i a rotation about the joint axis or a translation along it
/// (forward_kinematics.hpp). Written as data.joint_rotation[i] = R_i (3x3) and
/// data.joint_translation.col(i) = t_i (3), m, so that a point r in body i's
/// coordinates is R_i r + t_i in the parent's.
///
/// Spatial transforms follow Featherstone, "Rigid Body Dynamics Algorithms",
/// sec. 2.8, in the order of data.hpp. Parent to child, motion vectors (v; omega):
///   v_i = R^T (v_p + omega_p x t),   omega_i = R^T omega_p;
/// child to parent, force vectors (f; n):
///   f_p = R f_i,                     n_p = R n_i + t x (R f_i).
/// Real-time safe: no allocation, no exceptions.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Writes data.joint_rotation and data.joint_translation for q (nq), rad or m.
void update_joint_transforms(const Model& model, Data& data, const JointVector& q);

/// Parent-to-child transform of a motion vector m_p (6): X_i m_p.
inline Spatial motion_to_child(const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                               const Spatial& m_p) {
  Spatial out;
  out.head<3>().noalias() = R.transpose() * (m_p.head<3>() + m_p.tail<3>().cross(t));
  out.tail<3>().noalias() = R.transpose() * m_p.tail<3>();
  return out;
}

/// Child-to-parent transform of a force vector f_i (6): X_i^T f_i.
inline Spatial force_to_parent(const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                               const Spatial& f_i) {
  Spatial out;
  out.head<3>().noalias() = R * f_i.head<3>();
  out.tail<3>().noalias() = R * f_i.tail<3>();
  out.tail<3>() += t.cross(out.head<3>());
  return out;
}

/// The 6x6 child-to-parent force transform X^T = [R  0; [t]x R  R].
inline SpatialMatrix force_transform_to_parent(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Matrix3d tx;
  tx << 0.0, -t.z(), t.y(), t.z(), 0.0, -t.x(), -t.y(), t.x(), 0.0;
  SpatialMatrix X;
  X << R, Eigen::Matrix3d::Zero(), tx * R, R;
  return X;
}

/// Motion subspace S_i of joint i in body coordinates (6): (0; axis) for a
/// revolute joint, (axis; 0) for a prismatic one. The axis is the same in the
/// joint and the body frame, since the joint motion leaves it fixed.
inline Spatial motion_subspace(const Joint& joint) {
  Spatial s = Spatial::Zero();
  if (joint.type == JointType::kRevolute) {
    s.tail<3>() = joint.axis;
  } else {
    s.head<3>() = joint.axis;
  }
  return s;
}

/// Spatial cross product for motion vectors, v x m (Featherstone eq. 2.31): for
/// v = (u; w) and m = (m_u; m_w), (w x m_u + u x m_w; w x m_w).
inline Spatial cross_motion(const Spatial& v, const Spatial& m) {
  Spatial out;
  out.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  out.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return out;
}

/// Spatial cross product for force vectors, v x* f (Featherstone eq. 2.32): for
/// v = (u; w) and f = (f_u; f_w), (w x f_u; w x f_w + u x f_u).
inline Spatial cross_force(const Spatial& v, const Spatial& f) {
  Spatial out;
  out.head<3>() = v.tail<3>().cross(f.head<3>());
  out.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return out;
}

/// Reflected rotor inertia of joint i, k_r^2 I_m (the RRP course report's motor model,
/// sec. 4; Siciliano et al. 2009, ch. 7), kg*m^2 or kg.
inline double rotor_inertia(const Joint& joint) {
  return joint.drive.gear_ratio * joint.drive.gear_ratio * joint.drive.rotor_inertia;
}

}  // namespace ganglion
