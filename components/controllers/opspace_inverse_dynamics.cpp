#include "controllers/opspace_inverse_dynamics.hpp"

#include "common/model_params.hpp"
#include "robotics/dynamics/joint_friction.hpp"

namespace ganglion::components {

std::vector<ParamSpec> OpspaceInverseDynamics::param_specs() {
  return TaskController::param_specs(
      {"1/s^2", "task position gain per axis x y z rx ry rz (6 for pose, 3 for position)", "1/s",
       "task velocity gain per axis (6 for pose, 3 for position)"},
      {
          param::real_vector("posture", {})
              .unit("rad or m")
              .doc("null-space posture q_posture (one per model joint; empty: the model's "
                   "neutral())"),
          param::real("posture_kp", 25.0)
              .range(0.0, 1e9)
              .unit("1/s^2")
              .doc("null-space posture position gain"),
          param::real("posture_kd", 10.0)
              .range(0.0, 1e9)
              .unit("1/s")
              .doc("null-space posture velocity gain"),
          param::real("min_eigenvalue", 1e-8)
              .range(0.0, 1e9)
              .unit("1/kg or 1/(kg*m^2)")
              .doc("floor on the eigenvalues of J M^-1 J^T (damping of Lambda near "
                   "singularities)"),
          param::boolean("friction", true)
              .doc("add the model's joint friction at the measured velocity"),
      });
}

void OpspaceInverseDynamics::configure_law(const Params& params) {
  const int n = model_.nq();
  posture_ = params.reals("posture").empty() ? model_.neutral()
                                             : joint_vector_param(params, "posture", model_);
  posture_kp_ = params.real("posture_kp");
  posture_kd_ = params.real("posture_kd");
  os_.min_eigenvalue = params.real("min_eigenvalue");
  friction_ = params.boolean("friction");
  const int m = task_rows(task_);
  a_.setZero(m);
  force_.setZero(m);
  h_.setZero(n);
  tau0_.setZero(n);
}

void OpspaceInverseDynamics::on_activate() {
  TaskController::on_activate();
  damped_ticks_ = 0;
  damped_ = false;
}

bool OpspaceInverseDynamics::control(const Tick& tick, const JointState& s,
                                     JointVector& tau) noexcept {
  // Lambda, eta, Jbar, P; data.M = M, data.tau = h, frame pose of this q.
  operational_space(model_, *data_, s.q, s.qdot, frame_, task_, os_);
  h_ = data_->tau;
  if (os_.damping > 0.0) {
    ++damped_ticks_;
    if (!damped_) log(LogLevel::kWarning, "near a singularity: Lambda damped by %g", os_.damping);
    damped_ = true;
  } else {
    damped_ = false;
  }
  const Eigen::Isometry3d& pose = data_->frame_pose[static_cast<std::size_t>(frame_)];
  if (!read_setpoint(tick, pose)) return false;

  // Task: a* = a_d + Kd (v_d - v) + Kp e, F = Lambda a* + eta.
  const int m = task_rows(task_);
  const Eigen::Matrix<double, 6, 1> e = setpoint_error(pose);
  a_ = setpoint().acceleration().head(m) +
       kd_.cwiseProduct(setpoint().velocity().head(m) - os_.J * s.qdot) +
       kp_.cwiseProduct(e.head(m));
  force_.noalias() = os_.Lambda * a_;
  force_ += os_.eta;

  // Posture: tau_0 = M (Kp_n (q_posture - q) - Kd_n qdot) + h.
  tau0_ = posture_kp_ * (posture_ - s.q) - posture_kd_ * s.qdot;
  tau.noalias() = data_->M * tau0_;
  tau0_ = tau + h_;

  // tau = J^T F + P tau_0 (+ friction).
  tau.noalias() = os_.J.transpose() * force_;
  tau.noalias() += os_.P * tau0_;
  if (friction_) tau += joint_friction(model_, *data_, s.qdot);
  return true;
}

}  // namespace ganglion::components
