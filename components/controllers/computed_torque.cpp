#include "controllers/computed_torque.hpp"

#include "robotics/dynamics/joint_friction.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> ComputedTorque::param_specs() {
  return {
      model_param_spec(),
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "1/s^2",
       "position gain per joint: acceleration per unit error (one per model joint)"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "1/s",
       "velocity gain per joint: acceleration per unit velocity error (one per model joint)"},
      {"friction", ParamType::boolean, true, -kInf, kInf, "",
       "add the model's joint friction at the measured velocity"},
  };
}

void ComputedTorque::on_configure(const Params& params) {
  model_ = load_model_param(params);
  const int n = model_.nq();
  kp_ = joint_gains(params, "kp", n, model_.name);
  kd_ = joint_gains(params, "kd", n, model_.name);
  friction_ = params.boolean("friction");
  data_ = std::make_unique<Data>(model_);
  a_.setZero(n);
  setpoint_.resize(n);
}

void ComputedTorque::on_activate() {
  setpoint_.reset();
}

UpdateStatus ComputedTorque::update(const Tick&) noexcept {
  if (!state.has_value()) return UpdateStatus::ok;  // nothing measured yet
  if (!setpoint_.read(*this, state, reference)) return UpdateStatus::fault;
  const JointState& s = state.value();
  const JointCommand& r = setpoint_.setpoint();
  a_ = r.qddot + kd_.cwiseProduct(r.qdot - s.qdot) + kp_.cwiseProduct(r.q - s.q);
  JointEffort& out = effort.value();
  out.tau = rnea(model_, *data_, s.q, s.qdot, a_);
  if (friction_) out.tau += joint_friction(model_, *data_, s.qdot);
  out.tau += r.effort;
  if (!out.tau.allFinite()) {
    fault("computed effort is not finite");
    return UpdateStatus::fault;
  }
  effort.commit();
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
