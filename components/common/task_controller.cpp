#include "common/task_controller.hpp"

#include <cmath>

#include "common/joint_setpoint.hpp"
#include "common/model_params.hpp"
#include "common/publish_effort.hpp"

namespace ganglion::components {

std::vector<ParamSpec> TaskController::param_specs(const GainDocs& gains,
                                                   std::vector<ParamSpec> extra) {
  std::vector<ParamSpec> specs = {
      model_param(),
      frame_param(),
      task_param(),
  };
  for (ParamSpec& g : gain_params(gains)) specs.push_back(std::move(g));
  specs.push_back(reference_timeout_param());
  specs.insert(specs.end(), extra.begin(), extra.end());
  return specs;
}

void TaskController::on_configure(const Params& params) {
  model_ = load_model_param(params);
  frame_ = frame_index_param(params, model_);
  task_ = task_space_param(params);
  kp_ = task_gains(params, "kp", task_);
  kd_ = task_gains(params, "kd", task_);
  data_.emplace(model_);
  setpoint_.configure(std::llround(params.real("reference_timeout") * 1e9));
  configure_law(params);
}

void TaskController::on_activate() {
  setpoint_.reset();
}

UpdateStatus TaskController::update(const Tick& tick) noexcept {
  if (!state.has_value()) return UpdateStatus::kOk;  // nothing measured yet
  const JointState& s = state.value();
  if (!check_joint_state(*this, s, model_.nq())) return UpdateStatus::kFault;
  JointVector& tau = effort.value().tau;
  tau.resize(model_.nq());
  if (!control(tick, s, tau)) return UpdateStatus::kFault;
  return publish_effort(*this, effort);
}

}  // namespace ganglion::components
