#include "robotics/dynamics/crba.hpp"

#include "robotics/dynamics/joint_transforms.hpp"

namespace ganglion {

const JointMatrix& crba(const Model& model, Data& data, const JointVector& q) {
  const int n = model.nq();
  update_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {
    data.composite_inertia[static_cast<std::size_t>(i)] =
        data.body_spatial_inertia[static_cast<std::size_t>(i)];
  }
  data.M.setZero(n, n);
  for (int i = n - 1; i >= 0; --i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    const SpatialMatrix& Ic = data.composite_inertia[ui];  // complete: children have index > i
    // F = I^c_i S_i: a column pair of I^c_i combined along the axis.
    Spatial F = joint.type == JointType::kRevolute ? (Ic.leftCols<3>() * joint.axis).eval()
                                                   : (Ic.rightCols<3>() * joint.axis).eval();
    data.M(i, i) = (joint.type == JointType::kRevolute ? joint.axis.dot(F.head<3>())
                                                       : joint.axis.dot(F.tail<3>())) +
                   rotor_inertia(joint);
    int j = i;
    while (model.joints[static_cast<std::size_t>(j)].parent >= 0) {
      const auto uj = static_cast<std::size_t>(j);
      F = force_to_parent(data.joint_rotation[uj], data.joint_translation.col(j), F);
      j = model.joints[uj].parent;
      const Joint& aj = model.joints[static_cast<std::size_t>(j)];
      const double mij =
          aj.type == JointType::kRevolute ? aj.axis.dot(F.head<3>()) : aj.axis.dot(F.tail<3>());
      data.M(i, j) = mij;
      data.M(j, i) = mij;
    }
    if (joint.parent >= 0) {
      // I^c_p += X^T I^c_i X, X^T the child-to-parent force transform.
      const SpatialMatrix Xt =
          force_transform_to_parent(data.joint_rotation[ui], data.joint_translation.col(i));
      data.composite_inertia[static_cast<std::size_t>(joint.parent)].noalias() +=
          Xt * Ic * Xt.transpose();
    }
  }
  return data.M;
}

}  // namespace ganglion
