#include "controllers/opspace_inverse_dynamics.hpp"

#include "controllers/joint_inputs.hpp"
#include "robotics/dynamics/joint_friction.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> OpspaceInverseDynamics::param_specs() {
  return {
      model_param_spec(),
      frame_param_spec(),
      task_param_spec(),
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "1/s^2",
       "task position gain per axis x y z rx ry rz (6 for pose, 3 for position)"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "1/s",
       "task velocity gain per axis (6 for pose, 3 for position)"},
      {"posture", ParamType::real_vector, std::vector<double>{}, -kInf, kInf, "rad or m",
       "null-space posture q_posture (one per model joint; empty: the model's neutral())"},
      {"posture_kp", ParamType::real, 25.0, 0.0, 1e9, "1/s^2", "null-space posture position gain"},
      {"posture_kd", ParamType::real, 10.0, 0.0, 1e9, "1/s", "null-space posture velocity gain"},
      {"min_eigenvalue", ParamType::real, 1e-8, 0.0, 1e9, "1/kg or 1/(kg*m^2)",
       "floor on the eigenvalues of J M^-1 J^T (damping of Lambda near singularities)"},
      {"friction", ParamType::boolean, true, -kInf, kInf, "",
       "add the model's joint friction at the measured velocity"},
  };
}

void OpspaceInverseDynamics::on_configure(const Params& params) {
  model_ = load_model_param(params);
  const int n = model_.nq();
  frame_ = frame_param(params, model_);
  task_ = task_param(params);
  kp_ = task_gains(params, "kp", task_);
  kd_ = task_gains(params, "kd", task_);
  if (params.reals("posture").empty()) {
    posture_ = model_.neutral();
  } else {
    posture_ = joint_gains(params, "posture", n, model_.name);
  }
  posture_kp_ = params.real("posture_kp");
  posture_kd_ = params.real("posture_kd");
  os_.min_eigenvalue = params.real("min_eigenvalue");
  friction_ = params.boolean("friction");
  data_ = std::make_unique<Data>(model_);
  const int m = task_rows(task_);
  a_.setZero(m);
  force_.setZero(m);
  h_.setZero(n);
  tau0_.setZero(n);
}

void OpspaceInverseDynamics::on_activate() {
  setpoint_.reset();
  damped_ticks_ = 0;
  damped_ = false;
}

UpdateStatus OpspaceInverseDynamics::update(const Tick&) noexcept {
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
  // Lambda, eta, Jbar, P; data.M = M, data.tau = h, frame pose of this q.
  operational_space(model_, *data_, s.q, s.qdot, frame_, task_, os_);
  h_ = data_->tau;
  if (os_.damping > 0.0) {
    ++damped_ticks_;
    if (!damped_) log(LogLevel::warning, "near a singularity: Lambda damped by %g", os_.damping);
    damped_ = true;
  } else {
    damped_ = false;
  }
  const Eigen::Isometry3d& pose = data_->frame_pose[static_cast<std::size_t>(frame_)];
  if (!setpoint_.read(*this, reference, pose)) return UpdateStatus::fault;

  // Task: a* = a_d + Kd (v_d - v) + Kp e, F = Lambda a* + eta.
  const int m = task_rows(task_);
  const Eigen::Matrix<double, 6, 1> e =
      pose_error(setpoint_.position(), setpoint_.rotation(), pose);
  a_ = setpoint_.acceleration().head(m) +
       kd_.cwiseProduct(setpoint_.velocity().head(m) - os_.J * s.qdot) +
       kp_.cwiseProduct(e.head(m));
  force_.noalias() = os_.Lambda * a_;
  force_ += os_.eta;

  // Posture: tau_0 = M (Kp_n (q_posture - q) - Kd_n qdot) + h.
  tau0_ = posture_kp_ * (posture_ - s.q) - posture_kd_ * s.qdot;
  JointEffort& out = effort.value();
  out.tau.noalias() = data_->M * tau0_;
  tau0_ = out.tau + h_;

  // tau = J^T F + P tau_0 (+ friction).
  out.tau.noalias() = os_.J.transpose() * force_;
  out.tau.noalias() += os_.P * tau0_;
  if (friction_) out.tau += joint_friction(model_, *data_, s.qdot);
  if (!out.tau.allFinite()) {
    fault("computed effort is not finite");
    return UpdateStatus::fault;
  }
  effort.commit();
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
