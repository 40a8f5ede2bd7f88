#include "estimators/velocity.hpp"

#include <cmath>

#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> VelocityEstimator::param_specs() {
  return {
      param::real("cutoff_hz")
          .range(1e-6, 1e9)
          .unit("Hz")
          .doc("-3 dB frequency f_c of the low-pass after the difference; tau = 1 / (2 pi f_c)"),
  };
}

void VelocityEstimator::on_configure(const Params& params) {
  const double fc = params.real("cutoff_hz");
  tau_ = 1.0 / (2.0 * M_PI * fc);
}

void VelocityEstimator::on_activate() {
  primed_ = false;
  last_ns_ = 0;
  last_q_.resize(0);
  qdot_.resize(0);
}

UpdateStatus VelocityEstimator::update(const Tick&) noexcept {
  if (!state.is_fresh()) return UpdateStatus::kOk;
  const Sample<JointState>& s = state.sample();
  const JointState& in = s.value;
  const int n = in.size();
  if (!in.q.allFinite()) {
    fault("state q is not finite");
    return UpdateStatus::kFault;
  }
  if (!primed_) {
    last_q_ = in.q;
    qdot_.setZero(n);
    primed_ = true;
  } else {
    if (n != last_q_.size()) {
      fault("state changed its number of joints");
      return UpdateStatus::kFault;
    }
    if (s.stamp_ns <= last_ns_) {
      fault("state stamp did not advance");
      return UpdateStatus::kFault;
    }
    const double dt = static_cast<double>(s.stamp_ns - last_ns_) * 1e-9;
    const double a = tau_ / (tau_ + dt);
    const double b = (1.0 - a) / dt;
    for (int i = 0; i < n; ++i) {
      qdot_[i] = a * qdot_[i] + b * (in.q[i] - last_q_[i]);
    }
    last_q_ = in.q;
  }
  last_ns_ = s.stamp_ns;
  JointState& out = estimate.value();
  out.q = in.q;
  out.qdot = qdot_;
  out.effort = in.effort;
  if (out.effort.size() != n) out.effort.setZero(n);
  estimate.commit();
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
