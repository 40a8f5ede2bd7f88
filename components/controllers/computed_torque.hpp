#pragma once
/// @file computed_torque.hpp
/// controllers.computed_torque: joint-space inverse dynamics control
/// (model-based feedback control, Siciliano et al. 2009, ch. 8; the RRP course report, sec. 6.2).

#include <vector>

#include "common/joint_controller.hpp"

namespace ganglion::components {

/// tau = M(q) a + C(q, qdot) qdot + g(q) + tau_f(qdot) + tau_ff, with the
/// auxiliary acceleration
///
///     a = qddot_d + Kd (qdot_d - qdot) + Kp (q_d - q)
///
/// evaluated as one RNEA call rnea(q, qdot, a) (M is never formed), plus the
/// model's joint friction tau_f at the measured velocity
/// (joint_friction.hpp: viscous, Coulomb, sigmoid; zero if the model has
/// none) when `friction` is true, plus the reference's effort tau_ff. On a
/// plant equal to the model the closed loop is the decoupled double
/// integrator qddot = a, i.e. e'' + Kd e' + Kp e = 0 per joint. The gains are
/// accelerations per unit error (1/s^2, 1/s), not efforts.
/// The set-point, its hold and reference_timeout, and the faults are
/// JointController's (common/joint_controller.hpp).
class ComputedTorque final : public ModelJointController {
 public:
  static constexpr const char* kType = "controllers.computed_torque";
  static constexpr const char* kDoc =
      "computed torque: tau = M(q) (qddot_d + kd edot + kp e) + C qdot + g (+ friction)";
  static std::vector<ParamSpec> param_specs();

 protected:
  void configure_law(const Params& params) override;
  void control(const Tick& tick, const JointState& s, const JointCommand& r,
               JointVector& tau) noexcept override;

 private:
  JointVector a_;  // auxiliary acceleration (n), rad/s^2 or m/s^2
  bool friction_ = true;
};

}  // namespace ganglion::components
