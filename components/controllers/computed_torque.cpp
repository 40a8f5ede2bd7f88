#include "controllers/computed_torque.hpp"

#include "robotics/dynamics/joint_friction.hpp"
#include "robotics/dynamics/rnea.hpp"

namespace ganglion::components {

std::vector<ParamSpec> ComputedTorque::param_specs() {
  return ModelJointController::param_specs(
      {"1/s^2", "position gain per joint: acceleration per unit error (one per model joint)", "1/s",
       "velocity gain per joint: acceleration per unit velocity error (one per model joint)"},
      {param::boolean("friction", true)
           .doc("add the model's joint friction at the measured velocity")});
}

void ComputedTorque::configure_law(const Params& params) {
  friction_ = params.boolean("friction");
  a_.setZero(model_.nq());
}

void ComputedTorque::control(const Tick&, const JointState& s, const JointCommand& r,
                             JointVector& tau) noexcept {
  a_ = r.qddot + kd_.cwiseProduct(r.qdot - s.qdot) + kp_.cwiseProduct(r.q - s.q);
  tau = rnea(model_, *data_, s.q, s.qdot, a_);
  if (friction_) tau += joint_friction(model_, *data_, s.qdot);
  tau += r.effort;
}

}  // namespace ganglion::components
