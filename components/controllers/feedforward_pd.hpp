#pragma once
/// @file feedforward_pd.hpp
/// controllers.feedforward_pd: inverse-dynamics feed-forward along the
/// desired trajectory plus PD feedback (seed 002 "feedforward control").

#include <memory>
#include <vector>

#include "controllers/joint_inputs.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// tau = tau_id(q_d, qdot_d, qddot_d) + Kp (q_d - q) + Kd (qdot_d - qdot) + tau_ff, with
///
///     tau_id = M(q_d) qddot_d + C(q_d, qdot_d) qdot_d + g(q_d) [+ tau_f(qdot_d)]
///
/// the model's inverse dynamics (one RNEA call) at the desired trajectory,
/// not at the measured state: the feed-forward depends on the plan only
/// (seed 002: it assumes q ~ q_d, qdot ~ qdot_d), and feedback is a plain
/// PD with effort gains. Friction (the model's, at qdot_d) is included when
/// `friction` is true. tau_ff is the reference's effort. Until a reference
/// arrives, holds the first measured position (tau_id = g(q_hold)).
/// A state or reference of the wrong size or not finite is a fault.
class FeedforwardPd final : public Component {
 public:
  static constexpr const char* kType = "controllers.feedforward_pd";
  static constexpr const char* kDoc =
      "feed-forward + PD: tau = ID(q_d, qdot_d, qddot_d) + kp e + kd edot";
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
  JointVector kp_;              // (n), N*m/rad or N/m
  JointVector kd_;              // (n), N*m*s/rad or N*s/m
  bool friction_ = true;
  JointSetpoint setpoint_;
};

}  // namespace ganglion::components
