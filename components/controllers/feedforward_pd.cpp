#include "controllers/feedforward_pd.hpp"

#include "robotics/dynamics/joint_friction.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> FeedforwardPd::param_specs() {
  return {
      model_param_spec(),
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m/rad or N/m",
       "proportional gain per joint (one per model joint)"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m*s/rad or N*s/m",
       "derivative gain per joint (one per model joint)"},
      {"friction", ParamType::boolean, true, -kInf, kInf, "",
       "add the model's joint friction at the desired velocity to the feed-forward"},
  };
}

void FeedforwardPd::on_configure(const Params& params) {
  model_ = load_model_param(params);
  const int n = model_.nq();
  kp_ = joint_gains(params, "kp", n, model_.name);
  kd_ = joint_gains(params, "kd", n, model_.name);
  friction_ = params.boolean("friction");
  data_ = std::make_unique<Data>(model_);
  setpoint_.resize(n);
}

void FeedforwardPd::on_activate() {
  setpoint_.reset();
}

UpdateStatus FeedforwardPd::update(const Tick&) noexcept {
  if (!state.has_value()) return UpdateStatus::ok;  // nothing measured yet
  if (!setpoint_.read(*this, state, reference)) return UpdateStatus::fault;
  const JointState& s = state.value();
  const JointCommand& r = setpoint_.setpoint();
  JointEffort& out = effort.value();
  out.tau = rnea(model_, *data_, r.q, r.qdot, r.qddot);
  if (friction_) out.tau += joint_friction(model_, *data_, r.qdot);
  out.tau += kp_.cwiseProduct(r.q - s.q) + kd_.cwiseProduct(r.qdot - s.qdot) + r.effort;
  if (!out.tau.allFinite()) {
    fault("computed effort is not finite");
    return UpdateStatus::fault;
  }
  effort.commit();
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
