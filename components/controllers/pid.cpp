#include "controllers/pid.hpp"

#include <algorithm>

#include "common/model_params.hpp"
#include "robotics/math/constants.hpp"

namespace ganglion::components {

std::vector<ParamSpec> Pid::param_specs() {
  return {
      param::real_vector("kp")
          .range(0.0, 1e9)
          .unit("N*m/rad or N/m")
          .doc("proportional gain per joint; its length sets n"),
      param::real_vector("ki")
          .range(0.0, 1e9)
          .unit("N*m/(rad*s) or N/(m*s)")
          .doc("integral gain per joint (n entries)"),
      param::real_vector("kd")
          .range(0.0, 1e9)
          .unit("N*m*s/rad or N*s/m")
          .doc("derivative gain per joint (n entries)"),
      param::real_vector("effort_limit", {})
          .min(0.0)
          .unit("N*m or N")
          .doc("output and integral bound per joint (n entries; empty: unbounded)"),
      reference_timeout_param(),
  };
}

void Pid::on_configure(const Params& params) {
  kp_ = joint_count_param(params, "kp");
  const int n = static_cast<int>(kp_.size());
  ki_ = joint_vector_param(params, "ki", n);
  kd_ = joint_vector_param(params, "kd", n);
  if (params.reals("effort_limit").empty()) {
    limit_.setConstant(n, kInf);
  } else {
    limit_ = joint_vector_param(params, "effort_limit", n);
  }
  z_.setZero(n);
  configure_setpoint(params, n);
}

void Pid::on_activate() {
  JointController::on_activate();
  z_.setZero();
}

void Pid::control(const Tick& tick, const JointState& s, const JointCommand& r,
                  JointVector& tau) noexcept {
  const double dt = tick.period();
  for (int i = 0; i < kp_.size(); ++i) {
    const double e = r.q[i] - s.q[i];
    const double pd = kp_[i] * e + kd_[i] * (r.qdot[i] - s.qdot[i]) + r.effort[i];
    // Take the integration step unless it winds further into saturation.
    double z = z_[i] + ki_[i] * e * dt;
    const double u = pd + z;
    const bool winding_up = (u > limit_[i] && e > 0.0) || (u < -limit_[i] && e < 0.0);
    if (!winding_up) z_[i] = std::clamp(z, -limit_[i], limit_[i]);
    tau[i] = std::clamp(pd + z_[i], -limit_[i], limit_[i]);
  }
}

}  // namespace ganglion::components
