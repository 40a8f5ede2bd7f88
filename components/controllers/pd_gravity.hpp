#pragma once
/// @file pd_gravity.hpp
/// controllers.pd_gravity: joint PD with gravity compensation and the two
/// variants of seed 004 sec. 6.1 (no compensation; constant g(q_d)).

#include <memory>
#include <vector>

#include "controllers/joint_inputs.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// What the gravity term of controllers.pd_gravity is.
enum class GravityTerm {
  kMeasured,  ///< g(q) at the measured position (seed 002 "PD with gravity compensation")
  kOff,       ///< none: a plain PD, which settles with the error e = Kp^-1 g(q) at rest
  kDesired,   ///< g(q_d) at the current reference position, recomputed every tick
};

/// tau = Kp (q_d - q) + Kd (qdot_d - qdot) + g_term + tau_ff (seed 002 / seed 004 sec. 6.1),
/// diagonal gains, g from RNEA with zero velocity and acceleration on the
/// `model`. With gravity "desired" the term is g(q_d) for the reference of
/// this tick: constant for a set-point (seed 004's "constant g(q_d)"
/// experiment), following q_d for a trajectory. tau_ff is the reference's
/// effort. Until a reference arrives, holds the first measured position.
/// A state or reference of the wrong size or not finite is a fault.
class PdGravity final : public Component {
 public:
  static constexpr const char* kType = "controllers.pd_gravity";
  static constexpr const char* kDoc =
      "joint PD + gravity: tau = kp e + kd edot + g (g(q), none, or g(q_d))";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "measured joint state (n = model joints)"};
  Input<JointCommand> reference{
      this, "reference", "desired q, qdot and feed-forward effort (n)", {.required = false}};
  Output<JointEffort> effort{this, "effort", "commanded joint efforts (n), N*m or N"};

  /// Which gravity term is in use.
  GravityTerm gravity_term() const { return gravity_; }

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  Model model_;
  std::unique_ptr<Data> data_;  // sized at configure
  JointVector kp_;              // proportional gains (n), N*m/rad or N/m
  JointVector kd_;              // derivative gains (n), N*m*s/rad or N*s/m
  GravityTerm gravity_ = GravityTerm::kMeasured;
  JointSetpoint setpoint_;
};

}  // namespace ganglion::components
