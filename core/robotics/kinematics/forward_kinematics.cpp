#include "robotics/kinematics/forward_kinematics.hpp"

#include <cassert>
#include <cmath>

#include "robotics/math/sincos.hpp"
#include "robotics/model/axis_rotation.hpp"

namespace ganglion {

namespace {

// out = M * Motion(q) for one joint, where M = T_0p * X_i is the joint frame in
// the base. Axis-aligned revolute joints rotate two columns of M in place of a
// full 3x3 product (M Rz(q) = [c m0 + s m1, -s m0 + c m1, m2]).
// out = Parent * X * Motion(q) for one joint: Parent = (Rp, pp) the parent
// body's pose, X = (Rx, px) the placement. Written on 3x3 blocks: Eigen's
// Isometry3d * Isometry3d multiplies the full 4x4 matrices. Axis-aligned
// revolute joints rotate two columns of M = Rp Rx instead of a 3x3 product
// (M Rz(q) = [c m0 + s m1, c m1 - s m0, m2]). Also returns the joint axis in base axes.
inline void joint_pose(const Joint& joint, AxisKind kind, const PlacementShape& shape, double q,
                       double s, double c, const Eigen::Matrix3d& Rp, const Eigen::Vector3d& pp,
                       Eigen::Isometry3d& out, Eigen::Vector3d& axis) {
  Eigen::Matrix3d M;  // Rp * Rx: the joint frame's axes in the base
  if (shape.signed_permutation) {
    for (int j = 0; j < 3; ++j) M.col(j) = shape.sign[j] * Rp.col(shape.index[j]);
  } else {
    M.noalias() = Rp.lazyProduct(joint.placement.linear());
  }
  out.translation().noalias() = Rp * joint.placement.translation();
  out.translation() += pp;
  switch (kind) {
    case AxisKind::kX:
      axis = M.col(0);
      break;
    case AxisKind::kY:
      axis = M.col(1);
      break;
    case AxisKind::kZ:
      axis = M.col(2);
      break;
    default:
      axis.noalias() = M * joint.axis;
      break;  // AxisKind::kGeneral
  }
  if (joint.type == JointType::kPrismatic) {
    out.linear() = M;
    out.translation() += q * axis;
    return;
  }
  rotate_about_joint_axis(M, kind, joint.axis, q, c, s, out.linear());
}

void body_sweep(const Model& model, Data& data, const JointVector& q, int last_body) {
  assert(q.size() == model.nq() && "forward_kinematics: q has the wrong size");
  // All sines and cosines first: independent of each other, so the CPU
  // overlaps their latencies instead of waiting for each inside the sweep.
  double sines[kMaxJoints];
  double cosines[kMaxJoints];
  for (int i = 0; i <= last_body; ++i) sincos(q[i], sines[i], cosines[i]);
  for (int i = 0; i <= last_body; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    static const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d& P =
        joint.parent < 0 ? kIdentity : data.body_pose[static_cast<std::size_t>(joint.parent)];
    Eigen::Vector3d axis;
    joint_pose(joint, model.axis_kind[ui], model.placement_shape[ui], q[i], sines[i], cosines[i],
               P.linear(), P.translation(), data.body_pose[ui], axis);
    data.axis_world.col(i) = axis;
  }
}

inline void frame_update(const Model& model, Data& data, int k) {
  const auto uk = static_cast<std::size_t>(k);
  const Frame& f = model.frames[uk];
  Eigen::Isometry3d& out = data.frame_pose[uk];
  switch (model.frame_kind[uk]) {
    case FrameKind::kOnBase:
      return;  // constant, written by Data's constructor
    case FrameKind::kBodyOrigin: {
      const Eigen::Isometry3d& B = data.body_pose[static_cast<std::size_t>(f.body)];
      out.linear() = B.linear();
      out.translation() = B.translation();
      return;
    }
    case FrameKind::kTranslated: {
      const Eigen::Isometry3d& B = data.body_pose[static_cast<std::size_t>(f.body)];
      out.linear() = B.linear();
      out.translation().noalias() = B.linear() * f.placement.translation();
      out.translation() += B.translation();
      return;
    }
    default:
      compose(data.body_pose[static_cast<std::size_t>(f.body)], f.placement, out);
      return;
  }
}

}  // namespace

void update_frame_poses(const Model& model, Data& data) {
  const int nframes = model.nframes();
  for (int k = 0; k < nframes; ++k) frame_update(model, data, k);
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
