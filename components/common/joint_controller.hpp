#pragma once
/// @file joint_controller.hpp
/// The skeleton every joint-space controller shares: its three ports, the
/// set-point logic of JointSetpoint (hold, reference timeout, checks), and the
/// effort check at the end of the tick. A controller writes only its law:
///
///     class MyLaw final : public JointController {
///       void on_configure(const Params& p) override {
///         kp_ = joint_count_param(p, "kp");
///         configure_setpoint(p, kp_.size());
///       }
///       void control(const Tick&, const JointState& s, const JointCommand& r,
///                    JointVector& tau) noexcept override {
///         tau = kp_.cwiseProduct(r.q - s.q);
///       }
///     };
///
/// ModelJointController adds what a model-based law needs: the `model`
/// parameter, a Data workspace, and the `kp`/`kd` gains, one per model joint.

#include <optional>
#include <string>
#include <vector>

#include "common/joint_setpoint.hpp"
#include "common/model_params.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// A joint-space controller: state and reference in, effort out.
///
/// Each tick: nothing until a state has been measured; then the set-point
/// (JointSetpoint: the fresh reference, or a hold of the measured position);
/// then control() computes tau; a non-finite tau is a fault and is never
/// published (the actuator guard downstream then holds).
class JointController : public Component {
 public:
  Input<JointState> state{this, "state", "measured joint state (n)"};
  Input<JointCommand> reference{
      this, "reference", "desired q, qdot, qddot and feed-forward effort (n)", {.required = false}};
  Output<JointEffort> effort{this, "effort", "commanded joint efforts (n), N*m or N"};

  /// The set-point logic (for tests and monitors: holding(), stale()).
  const JointSetpoint& setpoint() const { return setpoint_; }

 protected:
  /// Sizes the set-point for n joints and reads `reference_timeout`
  /// (reference_timeout_param() must be among the component's specs).
  void configure_setpoint(const Params& params, int n);
  /// Forgets the held position. An override must call this one.
  void on_activate() override;
  /// The law: writes tau (n) for the measured state `s` and the set-point
  /// `r` of this tick. Real-time rules apply.
  virtual void control(const Tick& tick, const JointState& s, const JointCommand& r,
                       JointVector& tau) noexcept = 0;

 private:
  UpdateStatus update(const Tick& tick) noexcept final;

  JointSetpoint setpoint_;
};

/// Effort gains (N*m/rad, N*m*s/rad), the usual PD pair.
inline constexpr GainDocs kEffortGains{
    "N*m/rad or N/m", "proportional gain per joint (one per model joint)", "N*m*s/rad or N*s/m",
    "derivative gain per joint (one per model joint)"};

/// A joint controller on a robot model: `model`, `kp`, `kd` (one per model
/// joint) and `reference_timeout` are read by on_configure, which then calls
/// configure_law() for the law's own parameters.
class ModelJointController : public JointController {
 protected:
  /// The specs of model, kp, kd, reference_timeout, then `extra`.
  static std::vector<ParamSpec> param_specs(const GainDocs& gains,
                                            std::vector<ParamSpec> extra = {});
  /// The law's own parameters (after the model and gains are loaded).
  virtual void configure_law(const Params& params) { (void)params; }

  Model model_;
  std::optional<Data> data_;  // sized at configure
  JointVector kp_;            // position gains (n), unit per GainDocs
  JointVector kd_;            // velocity gains (n), unit per GainDocs

 private:
  void on_configure(const Params& params) final;
};

}  // namespace ganglion::components
