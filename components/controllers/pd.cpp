#include "controllers/pd.hpp"

#include <cmath>

#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> Pd::param_specs() {
  return {
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m/rad or N/m",
       "proportional gain per joint; its length sets n"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m*s/rad or N*s/m",
       "derivative gain per joint (n entries)"},
      {"reference_timeout", ParamType::real, 0.0, 0.0, 1e6, "s",
       "hold position when the reference is older than this (0: never)"},
  };
}

void Pd::on_configure(const Params& params) {
  const auto kp = params.reals("kp");
  if (kp.empty() || kp.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw ConfigError("parameter 'kp' must have 1.." + std::to_string(kMaxJoints) +
                      " entries, found " + std::to_string(kp.size()));
  }
  const auto kd = params.reals("kd", kp.size());
  const int n = static_cast<int>(kp.size());
  kp_ = Eigen::Map<const Eigen::VectorXd>(kp.data(), n);
  kd_ = Eigen::Map<const Eigen::VectorXd>(kd.data(), n);
  hold_q_.setZero(n);
  timeout_ns_ = static_cast<std::int64_t>(std::llround(params.real("reference_timeout") * 1e9));
}

void Pd::on_activate() {
  holding_ = false;
}

UpdateStatus Pd::update(const Tick& tick) noexcept {
  if (!state.has_value()) return UpdateStatus::ok;  // nothing measured yet
  const JointState& s = state.value();
  const int n = static_cast<int>(kp_.size());
  if (s.size() != n) {
    fault("state has the wrong number of joints");
    return UpdateStatus::fault;
  }
  JointEffort& out = effort.value();
  const bool stale = timeout_ns_ > 0 && tick.time_ns - reference.sample().stamp_ns > timeout_ns_;
  if (reference.has_value() && !stale) {
    holding_ = false;
    const JointCommand& r = reference.value();
    if (r.size() != n) {
      fault("reference has the wrong number of joints");
      return UpdateStatus::fault;
    }
    out.tau = kp_.cwiseProduct(r.q - s.q) + kd_.cwiseProduct(r.qdot - s.qdot) + r.effort;
  } else {
    if (!holding_) {
      hold_q_ = s.q;
      holding_ = true;
    }
    out.tau = kp_.cwiseProduct(hold_q_ - s.q) - kd_.cwiseProduct(s.qdot);
  }
  if (!out.tau.allFinite()) {
    fault("computed effort is not finite");
    return UpdateStatus::fault;
  }
  effort.commit();
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
