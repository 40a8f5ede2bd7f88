#include "robotics/model/data.hpp"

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
      ik_best_q(JointVector::Zero(model.nq())) {}

}  // namespace ganglion
