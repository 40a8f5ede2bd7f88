#include "robotics/dynamics/joint_transforms.hpp"

#include <cassert>

#include "robotics/math/sincos.hpp"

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
    switch (model.axis_kind[ui]) {
      case AxisKind::kZ:
        R.col(0) = c * Rx.col(0) + s * Rx.col(1);
        R.col(1) = c * Rx.col(1) - s * Rx.col(0);
        R.col(2) = Rx.col(2);
        break;
      case AxisKind::kX:
        R.col(0) = Rx.col(0);
        R.col(1) = c * Rx.col(1) + s * Rx.col(2);
        R.col(2) = c * Rx.col(2) - s * Rx.col(1);
        break;
      case AxisKind::kY:
        R.col(0) = c * Rx.col(0) - s * Rx.col(2);
        R.col(1) = Rx.col(1);
        R.col(2) = c * Rx.col(2) + s * Rx.col(0);
        break;
      default:
        R.noalias() = Rx * Eigen::AngleAxisd(q[i], joint.axis).toRotationMatrix();
        break;
    }
  }
}

}  // namespace ganglion
