#include "common/joint_setpoint.hpp"

namespace ganglion::components {

param::Builder reference_timeout_param() {
  return param::real("reference_timeout", 0.0)
      .range(0.0, 1e6)
      .unit("s")
      .doc("hold position when the reference is older than this (0: never)");
}

bool check_joint_state(Component& owner, const JointState& s, int n) noexcept {
  if (s.size() != n || s.qdot.size() != n) {
    owner.fault("state has the wrong number of joints");
    return false;
  }
  if (!s.q.allFinite() || !s.qdot.allFinite()) {
    owner.fault("state is not finite");
    return false;
  }
  return true;
}

void JointSetpoint::configure(int n, std::int64_t timeout_ns) {
  setpoint_.set_zero(n);
  timeout_ns_ = timeout_ns;
  reset();
}

bool JointSetpoint::read(Component& owner, const Tick& tick, const Input<JointState>& state,
                         const Input<JointCommand>& reference) noexcept {
  const int n = setpoint_.size();
  const JointState& s = state.value();
  if (!check_joint_state(owner, s, n)) return false;
  const bool arrived = reference.has_value();
  stale_ = arrived && timeout_ns_ > 0 && tick.time_ns - reference.sample().stamp_ns > timeout_ns_;
  if (arrived && !stale_) {
    const JointCommand& r = reference.value();
    if (r.size() != n || r.qdot.size() != n || r.qddot.size() != n || r.effort.size() != n) {
      owner.fault("reference has the wrong number of joints");
      return false;
    }
    if (!r.q.allFinite() || !r.qdot.allFinite() || !r.qddot.allFinite() || !r.effort.allFinite()) {
      owner.fault("reference is not finite");
      return false;
    }
    setpoint_ = r;
    holding_ = false;
    return true;
  }
  if (!holding_) {
    setpoint_.set_zero(n);
    setpoint_.q = s.q;
    holding_ = true;
  }
  return true;
}

}  // namespace ganglion::components
