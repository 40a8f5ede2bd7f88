#include "controllers/pid.hpp"

#include <algorithm>
#include <limits>

#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> Pid::param_specs() {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      {"kp", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m/rad or N/m",
       "proportional gain per joint; its length sets n"},
      {"ki", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m/(rad*s) or N/(m*s)",
       "integral gain per joint (n entries)"},
      {"kd", ParamType::real_vector, std::nullopt, 0.0, 1e9, "N*m*s/rad or N*s/m",
       "derivative gain per joint (n entries)"},
      {"effort_limit", ParamType::real_vector, std::vector<double>{}, 0.0, inf, "N*m or N",
       "output and integral bound per joint (n entries; empty: unbounded)"},
  };
}

void Pid::on_configure(const Params& params) {
  const auto kp = params.reals("kp");
  if (kp.empty() || kp.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw ConfigError("parameter 'kp' must have 1.." + std::to_string(kMaxJoints) +
                      " entries, found " + std::to_string(kp.size()));
  }
  const int n = static_cast<int>(kp.size());
  const auto ki = params.reals("ki", kp.size());
  const auto kd = params.reals("kd", kp.size());
  const auto limit = params.reals("effort_limit");
  if (!limit.empty() && limit.size() != kp.size()) {
    throw ConfigError("parameter 'effort_limit' has " + std::to_string(limit.size()) +
                      " entries, expected " + std::to_string(n) + " (one per joint) or none");
  }
  kp_ = Eigen::Map<const Eigen::VectorXd>(kp.data(), n);
  ki_ = Eigen::Map<const Eigen::VectorXd>(ki.data(), n);
  kd_ = Eigen::Map<const Eigen::VectorXd>(kd.data(), n);
  if (limit.empty()) {
    limit_.setConstant(n, std::numeric_limits<double>::infinity());
  } else {
    limit_ = Eigen::Map<const Eigen::VectorXd>(limit.data(), n);
  }
  z_.setZero(n);
  setpoint_.resize(n);
}

void Pid::on_activate() {
  z_.setZero();
  setpoint_.reset();
}

UpdateStatus Pid::update(const Tick& tick) noexcept {
  if (!state.has_value()) return UpdateStatus::ok;  // nothing measured yet
  if (!setpoint_.read(*this, state, reference)) return UpdateStatus::fault;
  const JointState& s = state.value();
  const JointCommand& r = setpoint_.setpoint();
  const double dt = tick.period();
  JointEffort& out = effort.value();
  out.tau.resize(kp_.size());
  for (int i = 0; i < kp_.size(); ++i) {
    const double e = r.q[i] - s.q[i];
    const double pd = kp_[i] * e + kd_[i] * (r.qdot[i] - s.qdot[i]) + r.effort[i];
    // Take the integration step unless it winds further into saturation.
    double z = z_[i] + ki_[i] * e * dt;
    const double u = pd + z;
    const bool winding_up = (u > limit_[i] && e > 0.0) || (u < -limit_[i] && e < 0.0);
    if (!winding_up) z_[i] = std::clamp(z, -limit_[i], limit_[i]);
    out.tau[i] = std::clamp(pd + z_[i], -limit_[i], limit_[i]);
  }
  if (!out.tau.allFinite()) {
    fault("computed effort is not finite");
    return UpdateStatus::fault;
  }
  effort.commit();
  return UpdateStatus::ok;
}

}  // namespace ganglion::components
