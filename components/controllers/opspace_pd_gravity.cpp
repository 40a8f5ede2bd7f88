#include "controllers/opspace_pd_gravity.hpp"

#include "controllers/joint_inputs.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> OpspacePdGravity::param_specs() {
  return {
      model_param_spec(),
      frame_param_spec(),
      task_param_spec(),
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N/m (x y z), N*m/rad (rx ry rz)",
       "task stiffness per axis (6 for pose, 3 for position)"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*s/m (x y z), N*m*s/rad (rx ry rz)",
       "task damping per axis (6 for pose, 3 for position)"},
      {"null_damping", ParamType::real, 0.0, 0.0, 1e9, "N*m*s/rad or N*s/m",
       "joint damping in the dynamically consistent null space (0: off)"},
  };
}

void OpspacePdGravity::on_configure(const Params& params) {
  model_ = load_model_param(params);
  frame_ = frame_param(params, model_);
  task_ = task_param(params);
  kp_ = task_gains(params, "kp", task_);
  kd_ = task_gains(params, "kd", task_);
  null_damping_ = params.real("null_damping");
  data_ = std::make_unique<Data>(model_);
  force_.setZero(task_rows(task_));
}

void OpspacePdGravity::on_activate() {
  setpoint_.reset();
}

UpdateStatus OpspacePdGravity::update(const Tick&) noexcept {
  if (!state.has_value()) return UpdateStatus::ok;  // nothing measured yet
  const JointState& s = state.value();
  const int n = model_.nq();
  if (s.size() != n || s.qdot.size() != n) {
    fault("state has the wrong number of joints");
    return UpdateStatus::fault;
  }
  if (!s.q.allFinite() || !s.qdot.allFinite()) {
    fault("state is not finite");
    return UpdateStatus::fault;
  }
  // Pose and Jacobian of the frame (and P, if the null space is damped).
  if (null_damping_ > 0.0) {
    operational_space(model_, *data_, s.q, s.qdot, frame_, task_, os_);
  } else {
    compute_frame_jacobian(model_, *data_, s.q, frame_);
  }
  const Eigen::Isometry3d& pose = data_->frame_pose[static_cast<std::size_t>(frame_)];
  if (!setpoint_.read(*this, reference, pose)) return UpdateStatus::fault;

  // F = Kp e + Kd (v_d - v), v = J qdot; tau = J^T F + g(q).
  const int m = task_rows(task_);
  const auto J = data_->J.topRows(m);
  const Eigen::Matrix<double, 6, 1> e =
      pose_error(setpoint_.position(), setpoint_.rotation(), pose);
  force_ =
      kp_.cwiseProduct(e.head(m)) + kd_.cwiseProduct(setpoint_.velocity().head(m) - J * s.qdot);
  JointEffort& out = effort.value();
  out.tau.noalias() = J.transpose() * force_;
  out.tau += gravity(model_, *data_, s.q);
  if (null_damping_ > 0.0) out.tau.noalias() -= null_damping_ * (os_.P * s.qdot);
  if (!out.tau.allFinite()) {
    fault("computed effort is not finite");
    return UpdateStatus::fault;
  }
  effort.commit();
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
