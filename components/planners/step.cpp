#include "planners/step.hpp"

#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> Step::param_specs() {
  return {
      param::real_vector("initial")
          .range(-1e9, 1e9)
          .unit("rad or m")
          .doc("reference before the step; its length sets n"),
      param::real_vector("final")
          .range(-1e9, 1e9)
          .unit("rad or m")
          .doc("reference from step_time on (n entries)"),
      param::real("step_time", 0.0).range(0.0, 1e9).unit("s").doc("time of the step"),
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
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
