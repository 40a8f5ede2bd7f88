#pragma once
/// @file pd.hpp
/// controllers.pd: joint-space PD law with feed-forward effort (Siciliano et al. 2009, ch. 8).

#include <vector>

#include "common/joint_controller.hpp"

namespace ganglion::components {

/// tau = Kp (q_ref - q) + Kd (qdot_ref - qdot) + tau_ff, with diagonal gains.
/// Until a reference arrives, holds the first measured position (zero
/// velocity reference). With reference_timeout > 0, a reference older than
/// that (by its sample stamp: an external source that fell silent) is
/// stale: the controller holds the position measured when it went stale,
/// until a newer reference arrives. A state or reference of the wrong size, or a
/// non-finite one, is a fault; the controller then stops publishing and the
/// actuator downstream sees a stale effort.
class Pd final : public JointController {
 public:
  static constexpr const char* kType = "controllers.pd";
  static constexpr const char* kDoc =
      "joint PD: tau = kp (q_ref - q) + kd (qdot_ref - qdot) + tau_ff";
  static std::vector<ParamSpec> param_specs();

 protected:
  void on_configure(const Params& params) override;
  void control(const Tick& tick, const JointState& s, const JointCommand& r,
               JointVector& tau) noexcept override;

 private:
  JointVector kp_;  // proportional gains (n), N*m/rad or N/m
  JointVector kd_;  // derivative gains (n), N*m*s/rad or N*s/m
};

}  // namespace ganglion::components
