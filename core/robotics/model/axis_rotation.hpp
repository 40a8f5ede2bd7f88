#pragma once
/// @file axis_rotation.hpp
/// R = M Rot(axis, q), the rotation every revolute joint applies to its
/// placement, written once for the forward-kinematics and the dynamics sweeps.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robotics/model/model.hpp"

namespace ganglion {

/// Writes R = M Rot(axis, q) with c = cos q and s = sin q. An axis-aligned
/// joint (kind kX, kY, kZ: the model's axis_kind) rotates two columns of M
/// into each other; a general axis goes through Eigen's angle-axis matrix.
/// `R` (a 3x3 matrix or a block of one) must not alias `M`. Real-time safe.
template <class Out>
inline void rotate_about_joint_axis(const Eigen::Matrix3d& M, AxisKind kind,
                                    const Eigen::Vector3d& axis, double q, double c, double s,
                                    Out&& R) {
  switch (kind) {
    case AxisKind::kZ:
      R.col(0) = c * M.col(0) + s * M.col(1);
      R.col(1) = c * M.col(1) - s * M.col(0);
      R.col(2) = M.col(2);
      break;
    case AxisKind::kX:
      R.col(0) = M.col(0);
      R.col(1) = c * M.col(1) + s * M.col(2);
      R.col(2) = c * M.col(2) - s * M.col(1);
      break;
    case AxisKind::kY:
      R.col(0) = c * M.col(0) - s * M.col(2);
      R.col(1) = M.col(1);
      R.col(2) = c * M.col(2) + s * M.col(0);
      break;
    default:  // AxisKind::kGeneral
      R.noalias() = M * Eigen::AngleAxisd(q, axis).toRotationMatrix();
      break;
  }
}

}  // namespace ganglion
