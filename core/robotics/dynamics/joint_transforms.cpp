#include "robotics/dynamics/joint_transforms.hpp"

#include <cassert>

#include "robotics/math/sincos.hpp"
#include "robotics/model/axis_rotation.hpp"

namespace ganglion {

void update_joint_transforms(const Model& model, Data& data, const JointVector& q) {
  assert(q.size() == model.nq() && "update_joint_transforms: q has the wrong size");
  const int n = model.nq();
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    const Eigen::Matrix3d& Rx = joint.placement.linear();
    Eigen::Matrix3d& R = data.joint_rotation[ui];
    auto t = data.joint_translation.col(i);
    t = joint.placement.translation();
    if (joint.type == JointType::kPrismatic) {
      R = Rx;
      t.noalias() += Rx * (q[i] * joint.axis);
      continue;
    }
    // R = Rx Rot(axis, q): axis-aligned joints rotate two columns of Rx.
    double s, c;
    sincos(q[i], s, c);
    rotate_about_joint_axis(Rx, model.axis_kind[ui], joint.axis, q[i], c, s, R);
  }
}

}  // namespace ganglion
