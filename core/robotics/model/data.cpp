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
      joint_rotation(static_cast<std::size_t>(model.nq()), Eigen::Matrix3d::Identity()),
      joint_translation(Eigen::Matrix3Xd::Zero(3, model.nq())),
      body_spatial_inertia(static_cast<std::size_t>(model.nq()), SpatialMatrix::Zero()),
      body_v(SpatialColumns::Zero(6, model.nq())),
      body_a(SpatialColumns::Zero(6, model.nq())),
      body_f(SpatialColumns::Zero(6, model.nq())),
      composite_mass(JointVector::Zero(model.nq())),
      composite_moment(Eigen::Matrix3Xd::Zero(3, model.nq())),
      composite_rotational(static_cast<std::size_t>(model.nq()), Eigen::Matrix3d::Zero()),
      composite_inertia(static_cast<std::size_t>(model.nq()), SpatialMatrix::Zero()),
      aba_U(SpatialColumns::Zero(6, model.nq())),
      aba_c(SpatialColumns::Zero(6, model.nq())),
      aba_pA(SpatialColumns::Zero(6, model.nq())),
      aba_D(JointVector::Zero(model.nq())),
      aba_u(JointVector::Zero(model.nq())),
      world_S(SpatialColumns::Zero(6, model.nq())),
      world_Sdot(SpatialColumns::Zero(6, model.nq())),
      world_v(SpatialColumns::Zero(6, model.nq())),
      C(JointMatrix::Zero(model.nq(), model.nq())),
      tau_friction(JointVector::Zero(model.nq())),
      tau(JointVector::Zero(model.nq())),
      qddot(JointVector::Zero(model.nq())),
      M(JointMatrix::Zero(model.nq(), model.nq())),
      M_inv(JointMatrix::Zero(model.nq(), model.nq())),
      M_llt(model.nq()),
      ik_q(JointVector::Zero(model.nq())),
      ik_dq(JointVector::Zero(model.nq())),
      ik_best_q(JointVector::Zero(model.nq())) {
  // Spatial inertia of each body about its own origin (Featherstone eq. 2.63):
  //   I = [ m 1      -m [c]x            ]
  //       [ m [c]x   Ic - m [c]x [c]x   ]
  // with c the centre of mass and Ic the rotational inertia about it, body axes.
  for (int i = 0; i < model.nq(); ++i) {
    const Inertia& in = model.inertias[static_cast<std::size_t>(i)];
    Eigen::Matrix3d cx;
    cx << 0.0, -in.com.z(), in.com.y(), in.com.z(), 0.0, -in.com.x(), -in.com.y(), in.com.x(), 0.0;
    SpatialMatrix& I = body_spatial_inertia[static_cast<std::size_t>(i)];
    I.topLeftCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
    I.topRightCorner<3, 3>() = -in.mass * cx;
    I.bottomLeftCorner<3, 3>() = in.mass * cx;
    I.bottomRightCorner<3, 3>() = in.inertia - in.mass * cx * cx;
  }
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
