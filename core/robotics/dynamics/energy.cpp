#include "robotics/dynamics/energy.hpp"

#include <cassert>

#include "robotics/dynamics/joint_transforms.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"

namespace ganglion {

double kinetic_energy(const Model& model, Data& data, const JointVector& q,
                      const JointVector& qdot) {
  assert(qdot.size() == model.nq() && "kinetic_energy: qdot has the wrong size");
  update_joint_transforms(model, data, q);
  double T = 0.0;
  for (int i = 0; i < model.nq(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    // v_i = X_i v_p + S_i qdot_i (joint_transforms.hpp).
    Spatial v = joint.parent < 0
                    ? Spatial::Zero().eval()
                    : motion_to_child(data.joint_rotation[ui], data.joint_translation.col(i),
                                      data.body_v.col(joint.parent));
    v += motion_subspace(joint) * qdot[i];
    data.body_v.col(i) = v;
    T += 0.5 * v.dot(data.body_spatial_inertia[ui] * v);
  }
  return T;
}

double potential_energy(const Model& model, Data& data, const JointVector& q) {
  forward_kinematics(model, data, q);
  double U = 0.0;
  for (int i = 0; i < model.nq(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Inertia& in = model.inertias[ui];
    U -= in.mass * model.gravity.dot(data.body_pose[ui] * in.com);
  }
  return U;
}

}  // namespace ganglion
