#include "robotics/dynamics/joint_friction.hpp"

#include <cassert>
#include <cmath>

namespace ganglion {

const JointVector& joint_friction(const Model& model, Data& data, const JointVector& qdot) {
  assert(qdot.size() == model.nq() && "joint_friction: qdot has the wrong size");
  data.tau_friction.resize(model.nq());
  for (int i = 0; i < model.nq(); ++i) {
    const JointDrive& d = model.joints[static_cast<std::size_t>(i)].drive;
    const double v = qdot[i];
    const double sign = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
    double tau = d.viscous_friction * v + d.coulomb_friction * sign;
    if (d.sigmoid_amplitude != 0.0) {
      tau += d.sigmoid_amplitude / (1.0 + std::exp(-d.sigmoid_steepness * (v + d.sigmoid_offset))) -
             d.sigmoid_amplitude / (1.0 + std::exp(-d.sigmoid_steepness * d.sigmoid_offset));
    }
    data.tau_friction[i] = tau;
  }
  return data.tau_friction;
}

}  // namespace ganglion
