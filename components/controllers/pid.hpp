#pragma once
/// @file pid.hpp
/// controllers.pid: joint-space PID with integrator clamping (Spong et al. 2006,
/// ch. 6).

#include <vector>

#include "common/joint_controller.hpp"

namespace ganglion::components {

/// Per joint i, at tick k with period dt and error e = q_ref - q:
///
///     z_k   = z_{k-1} + ki e_k dt            (the integral term, N*m or N)
///     u_k   = kp e_k + kd (qdot_ref - qdot) + z_k + tau_ff
///     tau_k = clamp(u_k, -effort_limit, effort_limit)
///
/// Anti-windup by conditional integration (clamping): the step ki e_k dt is
/// not taken when it would push u_k further beyond the limit on the side
/// where it is already saturated (u_k > limit and e_k > 0, or u_k < -limit
/// and e_k < 0); z itself is also kept within [-effort_limit, effort_limit].
/// So the integrator never grows while the output is saturated, and it
/// unwinds as soon as the error changes sign. The integral is kept in effort
/// units, so a change of ki does not make the output jump. On activation z = 0.
///
/// Until a reference arrives, holds the first measured position. A state or
/// reference of the wrong size, or a non-finite one, is a fault.
class Pid final : public JointController {
 public:
  static constexpr const char* kType = "controllers.pid";
  static constexpr const char* kDoc =
      "joint PID with integrator clamping: tau = clamp(kp e + kd edot + ki int e + tau_ff)";
  static std::vector<ParamSpec> param_specs();

  /// The integral term z (n), N*m or N (for tests and monitors).
  const JointVector& integral() const { return z_; }

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  void control(const Tick& tick, const JointState& s, const JointCommand& r,
               JointVector& tau) noexcept override;

 private:
  JointVector kp_;     // proportional gains (n), N*m/rad or N/m
  JointVector ki_;     // integral gains (n), N*m/(rad*s) or N/(m*s)
  JointVector kd_;     // derivative gains (n), N*m*s/rad or N*s/m
  JointVector limit_;  // effort limits (n), N*m or N (may be +inf)
  JointVector z_;      // integral term (n), N*m or N
};

}  // namespace ganglion::components
