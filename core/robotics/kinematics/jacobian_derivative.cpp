#include "robotics/kinematics/jacobian_derivative.hpp"

#include <cassert>

#include "robotics/kinematics/forward_kinematics.hpp"

namespace ganglion {

const Eigen::Matrix<double, 6, 1>& frame_jdot_qdot(const Model& model, Data& data,
                                                   const JointVector& q, const JointVector& qdot,
                                                   int frame) {
  assert(qdot.size() == model.nq());
  const Eigen::Isometry3d& T = frame_forward_kinematics(model, data, q, frame);
  const int last = model.frames[static_cast<std::size_t>(frame)].body;
  for (int i = 0; i <= last; ++i) {
    const Joint& joint = model.joints[static_cast<std::size_t>(i)];
    const Eigen::Vector3d o = data.body_pose[static_cast<std::size_t>(i)].translation();
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    Eigen::Vector3d wd = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
    Eigen::Vector3d r = o;  // the base origin is fixed: o_p = 0, w_p = v_p = 0
    if (joint.parent >= 0) {
      w = data.body_omega.col(joint.parent);
      v = data.body_velocity.col(joint.parent);
      wd = data.body_alpha.col(joint.parent);
      a = data.body_accel.col(joint.parent);
      r = o - data.body_pose[static_cast<std::size_t>(joint.parent)].translation();
    }
    const Eigen::Vector3d z = data.axis_world.col(i);
    const Eigen::Vector3d wxr = w.cross(r);
    Eigen::Vector3d vi = v + wxr;
    Eigen::Vector3d ai = a + wd.cross(r) + w.cross(wxr);
    Eigen::Vector3d wi = w, wdi = wd;
    if (joint.type == JointType::kRevolute) {
      wi += z * qdot[i];
      wdi += w.cross(z) * qdot[i];
    } else {
      vi += z * qdot[i];
      ai += 2.0 * qdot[i] * w.cross(z);
    }
    data.body_omega.col(i) = wi;
    data.body_velocity.col(i) = vi;
    data.body_alpha.col(i) = wdi;
    data.body_accel.col(i) = ai;
  }
  if (last < 0) {
    data.twist.setZero();
    data.jdot_qdot.setZero();
    return data.jdot_qdot;
  }
  const Eigen::Vector3d w = data.body_omega.col(last);
  const Eigen::Vector3d wd = data.body_alpha.col(last);
  const Eigen::Vector3d r =
      T.translation() - data.body_pose[static_cast<std::size_t>(last)].translation();
  const Eigen::Vector3d wxr = w.cross(r);
  data.twist.head<3>() = data.body_velocity.col(last) + wxr;
  data.twist.tail<3>() = w;
  data.jdot_qdot.head<3>() = data.body_accel.col(last) + wd.cross(r) + w.cross(wxr);
  data.jdot_qdot.tail<3>() = wd;
  return data.jdot_qdot;
}

}  // namespace ganglion
