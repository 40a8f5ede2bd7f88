#include "common/joint_controller.hpp"

#include <cmath>

#include "common/model_params.hpp"
#include "common/publish_effort.hpp"

namespace ganglion::components {

void JointController::configure_setpoint(const Params& params, int n) {
  setpoint_.configure(n, std::llround(params.real("reference_timeout") * 1e9));
}

void JointController::on_activate() {
  setpoint_.reset();
}

UpdateStatus JointController::update(const Tick& tick) noexcept {
  if (!state.has_value()) return UpdateStatus::kOk;  // nothing measured yet
  if (!setpoint_.read(*this, tick, state, reference)) return UpdateStatus::kFault;
  JointVector& tau = effort.value().tau;
  tau.resize(setpoint_.size());
  control(tick, state.value(), setpoint_.setpoint(), tau);
  return publish_effort(*this, effort);
}

std::vector<ParamSpec> ModelJointController::param_specs(const GainDocs& gains,
                                                         std::vector<ParamSpec> extra) {
  std::vector<ParamSpec> specs = {
      model_param(),
  };
  for (ParamSpec& g : gain_params(gains)) specs.push_back(std::move(g));
  specs.push_back(reference_timeout_param());
  specs.insert(specs.end(), extra.begin(), extra.end());
  return specs;
}

void ModelJointController::on_configure(const Params& params) {
  model_ = load_model_param(params);
  kp_ = joint_vector_param(params, "kp", model_);
  kd_ = joint_vector_param(params, "kd", model_);
  data_.emplace(model_);
  configure_setpoint(params, model_.nq());
  configure_law(params);
}

}  // namespace ganglion::components
