#include "robotics/kinematics/jacobian.hpp"

#include <cassert>

#include "robotics/kinematics/forward_kinematics.hpp"

namespace ganglion {

const Jacobian& frame_point_jacobian(const Model& model, Data& data, int frame,
                                     const Eigen::Vector3d& point, ReferenceFrame reference) {
  assert(frame >= 0 && frame < model.nframes());
  const Frame& f = model.frames[static_cast<std::size_t>(frame)];
  data.J.setZero(6, model.nq());
  // Pose of the frame from its body's pose (not data.frame_pose, which may be stale).
  Eigen::Isometry3d T = f.placement;
  if (f.body >= 0) compose(data.body_pose[static_cast<std::size_t>(f.body)], f.placement, T);
  const Eigen::Vector3d p = T * point;  // the point in base coordinates (3), m

  // Walk from the frame's body to the root: exactly the joints that move it.
  for (int i = f.body; i >= 0; i = model.joints[static_cast<std::size_t>(i)].parent) {
    const auto z = data.axis_world.col(i);
    if (model.joints[static_cast<std::size_t>(i)].type == JointType::kRevolute) {
      const Eigen::Vector3d r = p - data.body_pose[static_cast<std::size_t>(i)].translation();
      data.J.col(i).head<3>() = z.cross(r);
      data.J.col(i).tail<3>() = z;
    } else {
      data.J.col(i).head<3>() = z;
    }
  }
  if (reference == ReferenceFrame::kLocal) {
    const Eigen::Matrix3d Rt = T.linear().transpose();
    for (int i = f.body; i >= 0; i = model.joints[static_cast<std::size_t>(i)].parent) {
      data.J.col(i).head<3>() = Rt * data.J.col(i).head<3>();
      data.J.col(i).tail<3>() = Rt * data.J.col(i).tail<3>();
    }
  }
  return data.J;
}

const Jacobian& frame_jacobian(const Model& model, Data& data, int frame,
                               ReferenceFrame reference) {
  return frame_point_jacobian(model, data, frame, Eigen::Vector3d::Zero(), reference);
}

const Jacobian& compute_frame_jacobian(const Model& model, Data& data, const JointVector& q,
                                       int frame, ReferenceFrame reference) {
  frame_forward_kinematics(model, data, q, frame);
  return frame_jacobian(model, data, frame, reference);
}

}  // namespace ganglion
