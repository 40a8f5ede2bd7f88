#include "controllers/pd_gravity.hpp"

#include "robotics/dynamics/rnea.hpp"

namespace ganglion::components {

std::vector<ParamSpec> PdGravity::param_specs() {
  return ModelJointController::param_specs(
      kEffortGains, {param::string("gravity", "measured")
                         .doc("gravity term: 'measured' g(q), 'off' none, 'desired' g(q_d) at "
                              "the reference")});
}

void PdGravity::configure_law(const Params& params) {
  constexpr GravityTerm kTerms[] = {GravityTerm::kMeasured, GravityTerm::kOff,
                                    GravityTerm::kDesired};
  gravity_ = kTerms[params.choice("gravity", {"measured", "off", "desired"})];
}

void PdGravity::control(const Tick&, const JointState& s, const JointCommand& r,
                        JointVector& tau) noexcept {
  tau = kp_.cwiseProduct(r.q - s.q) + kd_.cwiseProduct(r.qdot - s.qdot) + r.effort;
  switch (gravity_) {
    case GravityTerm::kMeasured:
      tau += gravity(model_, *data_, s.q);
      break;
    case GravityTerm::kDesired:
      tau += gravity(model_, *data_, r.q);
      break;
    case GravityTerm::kOff:
      break;
  }
}

}  // namespace ganglion::components
