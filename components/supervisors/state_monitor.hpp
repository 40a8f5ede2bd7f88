#pragma once
/// @file state_monitor.hpp
/// supervisors.state_monitor: watches a joint state from a slow thread and
/// reports when it leaves its envelope or stops arriving.

#include <vector>

#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Each tick: ok = the state is fresh enough, finite and within
/// |q| <= position_limit and |qdot| <= velocity_limit. Publishes `ok` and
/// logs a warning through the telemetry tap when it changes (a supervisor
/// decides; this one only watches). A state older than `stale_after`
/// seconds counts as not ok.
class StateMonitor final : public Component {
 public:
  static constexpr const char* kType = "supervisors.state_monitor";
  static constexpr const char* kDoc = "flags a joint state that leaves its envelope or goes stale";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "joint state to watch (n)"};
  Output<bool> ok{this, "ok", "true while the state is fresh, finite and within limits"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  double position_limit_ = 0;  // rad or m
  double velocity_limit_ = 0;  // rad/s or m/s
  std::int64_t stale_after_ns_ = 0;
  bool last_ok_ = true;
};

}  // namespace ganglion::components
