#include "controllers/pd_gravity.hpp"

#include "robotics/dynamics/rnea.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> PdGravity::param_specs() {
  return {
      model_param_spec(),
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m/rad or N/m",
       "proportional gain per joint (one per model joint)"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m*s/rad or N*s/m",
       "derivative gain per joint (one per model joint)"},
      {"gravity", ParamType::string, std::string("measured"), -kInf, kInf, "",
       "gravity term: 'measured' g(q), 'off' none, 'desired' g(q_d) at the reference"},
  };
}

void PdGravity::on_configure(const Params& params) {
  constexpr GravityTerm kTerms[] = {GravityTerm::kMeasured, GravityTerm::kOff,
                                    GravityTerm::kDesired};
  gravity_ = kTerms[params.choice("gravity", {"measured", "off", "desired"})];
  model_ = load_model_param(params);
  const int n = model_.nq();
  kp_ = joint_gains(params, "kp", n, model_.name);
  kd_ = joint_gains(params, "kd", n, model_.name);
  data_ = std::make_unique<Data>(model_);
  setpoint_.resize(n);
}

void PdGravity::on_activate() {
  setpoint_.reset();
}

UpdateStatus PdGravity::update(const Tick&) noexcept {
  if (!state.has_value()) return UpdateStatus::ok;  // nothing measured yet
  if (!setpoint_.read(*this, state, reference)) return UpdateStatus::fault;
  const JointState& s = state.value();
  const JointCommand& r = setpoint_.setpoint();
  JointEffort& out = effort.value();
  out.tau = kp_.cwiseProduct(r.q - s.q) + kd_.cwiseProduct(r.qdot - s.qdot) + r.effort;
  switch (gravity_) {
    case GravityTerm::kMeasured:
      out.tau += gravity(model_, *data_, s.q);
      break;
    case GravityTerm::kDesired:
      out.tau += gravity(model_, *data_, r.q);
      break;
    case GravityTerm::kOff:
      break;
  }
  return publish_effort(*this, effort);
}

}  // namespace ganglion::components
