#include "controllers/pd.hpp"

#include "common/model_params.hpp"

namespace ganglion::components {

std::vector<ParamSpec> Pd::param_specs() {
  return {
      param::real_vector("kp")
          .range(0.0, 1e9)
          .unit("N*m/rad or N/m")
          .doc("proportional gain per joint; its length sets n"),
      param::real_vector("kd")
          .range(0.0, 1e9)
          .unit("N*m*s/rad or N*s/m")
          .doc("derivative gain per joint (n entries)"),
      reference_timeout_param(),
  };
}

void Pd::on_configure(const Params& params) {
  kp_ = joint_count_param(params, "kp");
  const int n = static_cast<int>(kp_.size());
  kd_ = joint_vector_param(params, "kd", n);
  configure_setpoint(params, n);
}

void Pd::control(const Tick&, const JointState& s, const JointCommand& r,
                 JointVector& tau) noexcept {
  tau = kp_.cwiseProduct(r.q - s.q) + kd_.cwiseProduct(r.qdot - s.qdot) + r.effort;
}

}  // namespace ganglion::components
