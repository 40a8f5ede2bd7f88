#include "controllers/feedforward_pd.hpp"

#include "robotics/dynamics/joint_friction.hpp"
#include "robotics/dynamics/rnea.hpp"

namespace ganglion::components {

std::vector<ParamSpec> FeedforwardPd::param_specs() {
  return ModelJointController::param_specs(
      kEffortGains,
      {param::boolean("friction", true)
           .doc("add the model's joint friction at the desired velocity to the feed-forward")});
}

void FeedforwardPd::configure_law(const Params& params) {
  friction_ = params.boolean("friction");
}

void FeedforwardPd::control(const Tick&, const JointState& s, const JointCommand& r,
                            JointVector& tau) noexcept {
  tau = rnea(model_, *data_, r.q, r.qdot, r.qddot);
  if (friction_) tau += joint_friction(model_, *data_, r.qdot);
  tau += kp_.cwiseProduct(r.q - s.q) + kd_.cwiseProduct(r.qdot - s.qdot) + r.effort;
}

}  // namespace ganglion::components
