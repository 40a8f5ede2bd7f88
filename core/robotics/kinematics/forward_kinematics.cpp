#include "robotics/kinematics/forward_kinematics.hpp"

#include <cassert>
#include <cmath>

namespace ganglion {

namespace {

// out = M * Motion(q) for one joint, where M = T_0p * X_i is the joint frame in
// the base. Axis-aligned revolute joints rotate two columns of M in place of a
// full 3x3 product (M Rz(q) = [c m0 + s m1, -s m0 + c m1, m2]).
void apply_joint_motion(const Joint& joint, AxisKind kind, double q, const Eigen::Isometry3d& M,
                        Eigen::Isometry3d& out) {
  out.translation() = M.translation();
  if (joint.type == JointType::kPrismatic) {
    out.linear() = M.linear();
    out.translation().noalias() += q * (M.linear() * joint.axis);
    return;
  }
  const double s = std::sin(q);
  const double c = std::cos(q);
  const auto m0 = M.linear().col(0);
  const auto m1 = M.linear().col(1);
  const auto m2 = M.linear().col(2);
  switch (kind) {
    case AxisKind::kZ:
      out.linear().col(0) = c * m0 + s * m1;
      out.linear().col(1) = c * m1 - s * m0;
      out.linear().col(2) = m2;
      break;
    case AxisKind::kX:
      out.linear().col(0) = m0;
      out.linear().col(1) = c * m1 + s * m2;
      out.linear().col(2) = c * m2 - s * m1;
      break;
    case AxisKind::kY:
      out.linear().col(0) = c * m0 - s * m2;
      out.linear().col(1) = m1;
      out.linear().col(2) = c * m2 + s * m0;
      break;
    case AxisKind::kGeneral:
      out.linear().noalias() = M.linear() * Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
      break;
  }
}

void body_sweep(const Model& model, Data& data, const JointVector& q, int last_body) {
  assert(q.size() == model.nq() && "forward_kinematics: q has the wrong size");
  for (int i = 0; i <= last_body; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    Eigen::Isometry3d M;  // joint frame i in the base
    if (joint.parent < 0) {
      M = joint.placement;
    } else {
      M = data.body_pose[static_cast<std::size_t>(joint.parent)] * joint.placement;
    }
    apply_joint_motion(joint, model.axis_kind[ui], q[i], M, data.body_pose[ui]);
    data.axis_world.col(i).noalias() = M.linear() * joint.axis;
  }
}

void frame_update(const Model& model, Data& data, int k) {
  const auto uk = static_cast<std::size_t>(k);
  const Frame& f = model.frames[uk];
  data.frame_pose[uk] =
      f.body < 0 ? f.placement : data.body_pose[static_cast<std::size_t>(f.body)] * f.placement;
}

}  // namespace

void update_frame_poses(const Model& model, Data& data) {
  for (int k = 0; k < model.nframes(); ++k) frame_update(model, data, k);
}

const std::vector<Eigen::Isometry3d>& forward_kinematics(const Model& model, Data& data,
                                                         const JointVector& q) {
  body_sweep(model, data, q, model.nq() - 1);
  update_frame_poses(model, data);
  return data.frame_pose;
}

const Eigen::Isometry3d& frame_forward_kinematics(const Model& model, Data& data,
                                                  const JointVector& q, int frame) {
  assert(frame >= 0 && frame < model.nframes());
  body_sweep(model, data, q, model.frames[static_cast<std::size_t>(frame)].body);
  frame_update(model, data, frame);
  return data.frame_pose[static_cast<std::size_t>(frame)];
}

}  // namespace ganglion
