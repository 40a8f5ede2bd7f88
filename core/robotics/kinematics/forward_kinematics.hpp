#pragma once
/// @file forward_kinematics.hpp
/// Forward kinematics: the pose of every body and named frame for a joint vector.
///
/// Forward sweep over the tree (parents first): for body i with parent p,
///   T_0i = T_0p * X_i * M_i(q_i),
/// X_i the constant joint placement and M_i the joint motion, a rotation
/// about the joint axis (Rodrigues) or a translation along it. For a DH chain
/// this is the product of the A_i matrices of Siciliano et al. 2009, ch. 2, and
/// of the RRP course report, sec. 1.2
/// (the loaders split each A_i into X_i and M_i). Frames: T_0f = T_0b * X_f.
///
/// Real-time safe: no allocation, no exceptions. q must have nq entries
/// (debug assert; Model::check_joint_vector is the throwing check).

#include <Eigen/Geometry>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Poses of all bodies (data.body_pose), joint axes (data.axis_world) and
/// frames (data.frame_pose) for q (nq), rad or m. Returns data.frame_pose.
const std::vector<Eigen::Isometry3d>& forward_kinematics(const Model& model, Data& data,
                                                         const JointVector& q);

/// Poses of only the bodies with index <= body(frame), which include all its
/// ancestors, and of that one frame. Returns data.frame_pose[frame], m.
/// Bodies above body(frame) and other frames are left stale.
const Eigen::Isometry3d& frame_forward_kinematics(const Model& model, Data& data,
                                                  const JointVector& q, int frame);

/// out = a * b for rigid transforms, on the 3x3 and 3x1 blocks (Eigen's
/// Isometry3d product multiplies full 4x4 matrices). out must not alias a or b.
inline void compose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                    Eigen::Isometry3d& out) {
  out.linear().noalias() = a.linear() * b.linear();
  out.translation().noalias() = a.linear() * b.translation();
  out.translation() += a.translation();
}

/// Poses of all frames from the body poses of the last forward kinematics.
void update_frame_poses(const Model& model, Data& data);

}  // namespace ganglion
