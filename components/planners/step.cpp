#include "planners/step.hpp"

#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> Step::param_specs() {
  return {
      {"initial", ParamType::real_vector, std::nullopt, -1e9, 1e9, "rad or m",
       "reference before the step; its length sets n"},
      {"final", ParamType::real_vector, std::nullopt, -1e9, 1e9, "rad or m",
       "reference from step_time on (n entries)"},
      {"step_time", ParamType::real, 0.0, 0.0, 1e9, "s", "time of the step"},
  };
}

void Step::on_configure(const Params& params) {
  const auto initial = params.reals("initial");
  if (initial.empty() || initial.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw ConfigError("parameter 'initial' must have 1.." + std::to_string(kMaxJoints) +
                      " entries, found " + std::to_string(initial.size()));
  }
  const auto final_q = params.reals("final", initial.size());
  const int n = static_cast<int>(initial.size());
  before_.set_zero(n);
  after_.set_zero(n);
  before_.q = Eigen::Map<const Eigen::VectorXd>(initial.data(), n);
  after_.q = Eigen::Map<const Eigen::VectorXd>(final_q.data(), n);
  step_time_ = params.real("step_time");
}

UpdateStatus Step::update(const Tick& tick) noexcept {
  reference.write(tick.time() >= step_time_ ? after_ : before_);
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
