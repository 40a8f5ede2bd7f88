#pragma once
/// @file pd.hpp
/// controllers.pd: joint-space PD law with feed-forward effort (seed 002).

#include <vector>

#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// tau = Kp (q_ref - q) + Kd (qdot_ref - qdot) + tau_ff, with diagonal gains.
/// Until a reference arrives, holds the first measured position (zero
/// velocity reference). With reference_timeout > 0, a reference older than
/// that (by its sample stamp: an external source that fell silent) is
/// stale: the controller holds the position measured when it went stale,
/// until a newer reference arrives. A state or reference of the wrong size, or a
/// non-finite one, is a fault; the controller then stops publishing and the
/// actuator downstream sees a stale effort.
class Pd final : public Component {
 public:
  static constexpr const char* kType = "controllers.pd";
  static constexpr const char* kDoc =
      "joint PD: tau = kp (q_ref - q) + kd (qdot_ref - qdot) + tau_ff";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "measured joint state (n)"};
  Input<JointCommand> reference{
      this, "reference", "desired q, qdot and feed-forward effort (n)", {.required = false}};
  Output<JointEffort> effort{this, "effort", "commanded joint efforts (n), N*m or N"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  JointVector kp_;      // proportional gains (n), N*m/rad or N/m
  JointVector kd_;      // derivative gains (n), N*m*s/rad or N*s/m
  JointVector hold_q_;  // position held until a (fresh) reference arrives (n)
  bool holding_ = false;
  std::int64_t timeout_ns_ = 0;  // reference_timeout, ns (0: a reference never goes stale)
};

}  // namespace ganglion::components
