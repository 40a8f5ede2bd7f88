#pragma once
/// @file feedforward_pd.hpp
/// controllers.feedforward_pd: inverse-dynamics feed-forward along the
/// desired trajectory plus PD feedback (feed-forward control, Siciliano et al. 2009, ch. 8).

#include <vector>

#include "common/joint_controller.hpp"

namespace ganglion::components {

/// tau = tau_id(q_d, qdot_d, qddot_d) + Kp (q_d - q) + Kd (qdot_d - qdot) + tau_ff, with
///
///     tau_id = M(q_d) qddot_d + C(q_d, qdot_d) qdot_d + g(q_d) [+ tau_f(qdot_d)]
///
/// the model's inverse dynamics (one RNEA call) at the desired trajectory,
/// not at the measured state: the feed-forward depends on the plan only
/// (it assumes q ~ q_d, qdot ~ qdot_d), and feedback is a plain
/// PD with effort gains. Friction (the model's, at qdot_d) is included when
/// `friction` is true. tau_ff is the reference's effort. Until a reference
/// arrives, holds the first measured position (tau_id = g(q_hold)); the
/// set-point, reference_timeout and the faults are JointController's.
class FeedforwardPd final : public ModelJointController {
 public:
  static constexpr const char* kType = "controllers.feedforward_pd";
  static constexpr const char* kDoc =
      "feed-forward + PD: tau = ID(q_d, qdot_d, qddot_d) + kp e + kd edot";
  static std::vector<ParamSpec> param_specs();

 protected:
  void configure_law(const Params& params) override;
  void control(const Tick& tick, const JointState& s, const JointCommand& r,
               JointVector& tau) noexcept override;

 private:
  bool friction_ = true;
};

}  // namespace ganglion::components
