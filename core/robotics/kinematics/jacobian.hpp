#pragma once
/// @file jacobian.hpp
/// Geometric Jacobian of any frame, or of any point fixed to a frame.
///
/// Differential kinematics, Siciliano eq. (3.30): column i of the
/// Jacobian of a point p is, if joint i is an ancestor of the point's body,
///   revolute:  [ z_i x (p - o_i) ; z_i ]      prismatic: [ z_i ; 0 ]
/// and zero otherwise, with z_i the joint axis and o_i a point on it (the body
/// origin), both in base coordinates. Rows are (linear; angular), so J qdot is
/// (velocity of p; angular velocity of the body).
///
/// Both functions read the body poses of the last forward kinematics (call
/// forward_kinematics or frame_forward_kinematics with the same q first), or
/// use compute_frame_jacobian. Real-time safe: no allocation, no exceptions.

#include <Eigen/Core>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"

namespace ganglion {

/// In which axes a Jacobian's rows are expressed. The velocity is always that
/// of the frame's origin (or the given point).
enum class ReferenceFrame {
  kWorldAligned,  ///< base-frame axes (the classical geometric Jacobian; KDL's default)
  kLocal,         ///< the frame's own axes (body Jacobian at the frame origin)
};

/// Jacobian (6 x nq) of frame `frame` into data.J; returns data.J.
const Jacobian& frame_jacobian(const Model& model, Data& data, int frame,
                               ReferenceFrame reference = ReferenceFrame::kWorldAligned);

/// Jacobian (6 x nq) of the point `point` (3, m, in frame coordinates) fixed
/// to frame `frame`, into data.J; returns data.J. With kLocal the rows are in
/// the frame's axes.
const Jacobian& frame_point_jacobian(const Model& model, Data& data, int frame,
                                     const Eigen::Vector3d& point,
                                     ReferenceFrame reference = ReferenceFrame::kWorldAligned);

/// frame_forward_kinematics(q) then frame_jacobian: one call for a controller.
const Jacobian& compute_frame_jacobian(const Model& model, Data& data, const JointVector& q,
                                       int frame,
                                       ReferenceFrame reference = ReferenceFrame::kWorldAligned);

}  // namespace ganglion
