#pragma once
/// @file computed_torque.hpp
/// controllers.computed_torque: joint-space inverse dynamics control
/// (seed 002 "model-based feedback control", seed 004 sec. 6.2).

#include <memory>
#include <vector>

#include "controllers/joint_inputs.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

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
/// Until a reference arrives, holds the first measured position. A state or
/// reference of the wrong size or not finite is a fault.
class ComputedTorque final : public Component {
 public:
  static constexpr const char* kType = "controllers.computed_torque";
  static constexpr const char* kDoc =
      "computed torque: tau = M(q) (qddot_d + kd edot + kp e) + C qdot + g (+ friction)";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "measured joint state (n = model joints)"};
  Input<JointCommand> reference{
      this, "reference", "desired q, qdot, qddot and feed-forward effort (n)", {.required = false}};
  Output<JointEffort> effort{this, "effort", "commanded joint efforts (n), N*m or N"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  Model model_;
  std::unique_ptr<Data> data_;  // sized at configure
  JointVector kp_;              // (n), 1/s^2
  JointVector kd_;              // (n), 1/s
  JointVector a_;               // auxiliary acceleration (n), rad/s^2 or m/s^2
  bool friction_ = true;
  JointSetpoint setpoint_;
};

}  // namespace ganglion::components
