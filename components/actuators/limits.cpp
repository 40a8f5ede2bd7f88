#include "actuators/limits.hpp"
#include "robotics/math/constants.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>

#include "robotics/dynamics/rnea.hpp"
#include "robotics/model/model_file.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

namespace {

// A per-joint parameter of 1 entry (for every joint) or n entries.
JointVector per_joint(const Params& params, const std::string& name, int n) {
  const auto v = params.reals(name);
  if (v.size() == 1) return JointVector::Constant(n, v[0]);
  if (static_cast<int>(v.size()) != n) {
    throw ConfigError("parameter '" + name + "' has " + std::to_string(v.size()) +
                      " entries, expected 1 (every joint) or " + std::to_string(n));
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}
}  // namespace

std::vector<ParamSpec> Limits::param_specs() {
  return {
      param::path("model", "")
          .doc("robot model (.urdf or DH .yaml): effort limits and g(q) for the hold; '' for none"),
      param::real_vector("effort_limit", {})
          .min(0.0)
          .unit("N*m or N")
          .doc("effort limit per joint (n entries; with a model the smaller limit applies)"),
      param::real_vector("hold_kp", {0.0})
          .range(0.0, 1e9)
          .unit("N*m/rad or N/m")
          .doc("hold stiffness towards the trip position (1 entry for all joints, or n)"),
      param::real_vector("hold_kd", {5.0})
          .range(0.0, 1e9)
          .unit("N*m*s/rad or N*s/m")
          .doc("hold damping (1 entry for all joints, or n); stable only for hold_kd * period < 2 "
               "M_ii"),
      param::real("command_timeout", 0.05)
          .range(0.0, 1e6)
          .unit("s")
          .doc("trip when the command is older than this (0: never)"),
  };
}

void Limits::on_configure(const Params& params) {
  const std::string& path = params.path("model");
  model_.reset();
  data_.reset();
  if (!path.empty()) {
    try {
      model_ = std::make_unique<Model>(load_model_file(path));
    } catch (const std::exception& e) {
      throw ConfigError("parameter 'model': cannot load the robot model '" + path +
                        "': " + e.what());
    }
    data_ = std::make_unique<Data>(*model_);
  }
  const auto given = params.reals("effort_limit");
  if (model_ == nullptr && given.empty()) {
    throw ConfigError("needs a 'model' or an 'effort_limit' to know the joints and their limits");
  }
  n_ = model_ != nullptr ? model_->nq() : static_cast<int>(given.size());
  if (n_ > kMaxJoints) {
    throw ConfigError("parameter 'effort_limit' has " + std::to_string(n_) + " entries, at most " +
                      std::to_string(kMaxJoints) + " joints");
  }
  if (!given.empty() && static_cast<int>(given.size()) != n_) {
    throw ConfigError("parameter 'effort_limit' has " + std::to_string(given.size()) +
                      " entries, the model '" + model_->name + "' has " + std::to_string(n_) +
                      " joints");
  }
  limit_.setConstant(n_, kInf);
  for (int i = 0; i < n_; ++i) {
    if (model_ != nullptr) limit_[i] = model_->joints[static_cast<std::size_t>(i)].limits.effort;
    if (!given.empty()) limit_[i] = std::min(limit_[i], given[static_cast<std::size_t>(i)]);
  }
  hold_kp_ = per_joint(params, "hold_kp", n_);
  hold_kd_ = per_joint(params, "hold_kd", n_);
  timeout_ns_ = static_cast<std::int64_t>(std::llround(params.real("command_timeout") * 1e9));
  q_trip_.setZero(n_);
}

void Limits::on_activate() {
  tripped_ = false;
  have_q_ = false;
  clamped_ticks_ = 0;
  reason_[0] = '\0';
  q_trip_.setZero(n_);
}

void Limits::on_deactivate() {
  write_hold(state_valid() ? &state.value() : nullptr);
  effort.flush();
}

bool Limits::state_valid() const noexcept {
  if (!state.has_value()) return false;
  const JointState& s = state.value();
  return s.size() == n_ && s.qdot.size() == n_ && s.q.allFinite() && s.qdot.allFinite();
}

void Limits::trip(const char* reason) noexcept {
  tripped_ = true;
  std::strncpy(reason_, reason, sizeof(reason_) - 1);
  reason_[sizeof(reason_) - 1] = '\0';
  log(LogLevel::kWarning, "tripped: %s; holding", reason_);
}

void Limits::write_hold(const JointState* s) noexcept {
  JointEffort& out = effort.value();
  out.tau.setZero(n_);
  if (model_ != nullptr && (s != nullptr || have_q_)) {
    out.tau = gravity(*model_, *data_, s != nullptr ? s->q : q_trip_);
  }
  if (s != nullptr) {
    out.tau += hold_kp_.cwiseProduct(q_trip_ - s->q) - hold_kd_.cwiseProduct(s->qdot);
  }
  out.tau = out.tau.cwiseMax(-limit_).cwiseMin(limit_);
  if (!out.tau.allFinite()) out.tau.setZero(n_);  // cannot happen with valid inputs
  effort.commit();
}

UpdateStatus Limits::update(const Tick& tick) noexcept {
  // The state: remember the last valid position (frozen once tripped).
  const bool valid = state_valid();
  const JointState* s = valid ? &state.value() : nullptr;
  if (!tripped_ && state.has_value() && !valid) trip("state has the wrong size or is not finite");
  if (!tripped_ && valid) {
    q_trip_ = s->q;
    have_q_ = true;
  }

  // An emergency stop holds whatever the command says.
  if (!tripped_ && tick.emergency_stop) trip("emergency stop");

  // The command: check it, or trip.
  if (!tripped_ && command.has_value()) {
    const JointEffort& c = command.value();
    if (c.size() != n_) {
      trip("command has the wrong number of joints");
    } else if (!c.tau.allFinite()) {
      trip("command is not finite (NaN or Inf)");
    } else if (timeout_ns_ > 0 && now_ns() - command.sample().stamp_ns > timeout_ns_) {
      trip("command is stale (older than command_timeout)");
    }
  }

  if (tripped_ || !command.has_value()) {
    write_hold(s);
    status.write(
        static_cast<std::int64_t>(tripped_ ? ActuatorStatus::kTripped : ActuatorStatus::kWaiting));
    return UpdateStatus::kOk;
  }

  // Pass the command through, clamped.
  const JointEffort& c = command.value();
  JointEffort& out = effort.value();
  out.tau = c.tau.cwiseMax(-limit_).cwiseMin(limit_);
  const bool clamped = out.tau != c.tau;
  if (clamped) ++clamped_ticks_;
  effort.commit();
  status.write(
      static_cast<std::int64_t>(clamped ? ActuatorStatus::kClamped : ActuatorStatus::kPassing));
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
