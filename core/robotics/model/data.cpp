#include "robotics/model/data.hpp"

#include <stdexcept>
#include <string>

namespace ganglion {

Data::Data(const Model& model)
    : body_pose(static_cast<std::size_t>(model.nq()), Eigen::Isometry3d::Identity()),
      frame_pose(static_cast<std::size_t>(model.nframes()), Eigen::Isometry3d::Identity()),
      axis_world(Eigen::Matrix3Xd::Zero(3, model.nq())),
      body_omega(Eigen::Matrix3Xd::Zero(3, model.nq())),
      body_velocity(Eigen::Matrix3Xd::Zero(3, model.nq())),
      body_alpha(Eigen::Matrix3Xd::Zero(3, model.nq())),
      body_accel(Eigen::Matrix3Xd::Zero(3, model.nq())),
      J(Jacobian::Zero(6, model.nq())),
      J_analytic(Jacobian::Zero(6, model.nq())),
      twist(Eigen::Matrix<double, 6, 1>::Zero()),
      jdot_qdot(Eigen::Matrix<double, 6, 1>::Zero()),
      ik_q(JointVector::Zero(model.nq())),
      ik_dq(JointVector::Zero(model.nq())),
      ik_best_q(JointVector::Zero(model.nq())) {
  // Frames fixed to the base never move: forward kinematics leaves them alone.
  for (int k = 0; k < model.nframes(); ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (model.frame_kind[uk] == FrameKind::kOnBase) frame_pose[uk] = model.frames[uk].placement;
  }
}

void check_data(const Model& model, const Data& data) {
  const auto joints = static_cast<int>(data.body_pose.size());
  const auto frames = static_cast<int>(data.frame_pose.size());
  if (joints != model.nq() || frames != model.nframes()) {
    throw std::invalid_argument("model '" + model.name + "': data has " + std::to_string(joints) +
                                " joints and " + std::to_string(frames) + " frames, the model " +
                                std::to_string(model.nq()) + " joints and " +
                                std::to_string(model.nframes()) + " frames");
  }
}

}  // namespace ganglion
