#include "supervisors/state_monitor.hpp"

#include <cmath>

namespace ganglion::components {

std::vector<ParamSpec> StateMonitor::param_specs() {
  return {
      param::real("position_limit", 1e3)
          .range(0.0, 1e9)
          .unit("rad or m")
          .doc("largest |q| allowed"),
      param::real("velocity_limit", 1e3)
          .range(0.0, 1e9)
          .unit("rad/s or m/s")
          .doc("largest |qdot| allowed"),
      param::real("stale_after", 0.5)
          .range(1e-6, 1e6)
          .unit("s")
          .doc("age at which the state is stale"),
  };
}

void StateMonitor::on_configure(const Params& params) {
  position_limit_ = params.real("position_limit");
  velocity_limit_ = params.real("velocity_limit");
  stale_after_ns_ = static_cast<std::int64_t>(std::llround(params.real("stale_after") * 1e9));
}

void StateMonitor::on_activate() {
  last_ok_ = true;
}

UpdateStatus StateMonitor::update(const Tick& tick) noexcept {
  bool now_ok = state.has_value() && tick.time_ns - state.sample().stamp_ns <= stale_after_ns_;
  if (now_ok) {
    const JointState& s = state.value();
    now_ok = s.q.allFinite() && s.qdot.allFinite() &&
             (s.q.size() == 0 || s.q.cwiseAbs().maxCoeff() <= position_limit_) &&
             (s.qdot.size() == 0 || s.qdot.cwiseAbs().maxCoeff() <= velocity_limit_);
  }
  if (now_ok != last_ok_) {
    log(now_ok ? LogLevel::kInfo : LogLevel::kWarning, "state %s",
        now_ok ? "back within its envelope" : "stale, non-finite or outside its envelope");
    last_ok_ = now_ok;
  }
  ok.write(now_ok);
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
