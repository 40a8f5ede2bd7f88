#pragma once
/// @file pd_gravity.hpp
/// controllers.pd_gravity: joint PD with gravity compensation and the two
/// variants of the RRP course report, sec. 6.1 (no compensation; constant g(q_d)).

#include <vector>

#include "common/joint_controller.hpp"

namespace ganglion::components {

/// What the gravity term of controllers.pd_gravity is.
enum class GravityTerm {
  kMeasured,  ///< g(q) at the measured position (PD + gravity, Siciliano et al. 2009, ch. 8)
  kOff,       ///< none: a plain PD, which settles with the error e = Kp^-1 g(q) at rest
  kDesired,   ///< g(q_d) at the current reference position, recomputed every tick
};

/// tau = Kp (q_d - q) + Kd (qdot_d - qdot) + g_term + tau_ff (Siciliano et al. 2009,
/// ch. 8; the RRP course report, sec. 6.1),
/// diagonal gains, g from RNEA with zero velocity and acceleration on the
/// `model`. With gravity "desired" the term is g(q_d) for the reference of
/// this tick: constant for a set-point (the RRP course report's "constant g(q_d)"
/// experiment), following q_d for a trajectory. tau_ff is the reference's
/// effort. The set-point, its hold and reference_timeout, and the faults are
/// JointController's (common/joint_controller.hpp).
class PdGravity final : public ModelJointController {
 public:
  static constexpr const char* kType = "controllers.pd_gravity";
  static constexpr const char* kDoc =
      "joint PD + gravity: tau = kp e + kd edot + g (g(q), none, or g(q_d))";
  static std::vector<ParamSpec> param_specs();

  /// Which gravity term is in use.
  GravityTerm gravity_term() const { return gravity_; }

 protected:
  void configure_law(const Params& params) override;
  void control(const Tick& tick, const JointState& s, const JointCommand& r,
               JointVector& tau) noexcept override;

 private:
  GravityTerm gravity_ = GravityTerm::kMeasured;
};

}  // namespace ganglion::components
