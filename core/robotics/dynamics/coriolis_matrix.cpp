#include "robotics/dynamics/coriolis_matrix.hpp"

#include <cassert>

#include "robotics/dynamics/joint_transforms.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/math/lie.hpp"

namespace ganglion {

namespace {

// The 6x6 matrix of m -> v x m for v = (u; w) (Featherstone eq. 2.31):
// [[w]x [u]x; 0 [w]x].
SpatialMatrix motion_cross_matrix(const Spatial& v) {
  SpatialMatrix X = SpatialMatrix::Zero();
  Eigen::Matrix3d ux, wx;
  ux << 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0;
  wx << 0.0, -v[5], v[4], v[5], 0.0, -v[3], -v[4], v[3], 0.0;
  X.topLeftCorner<3, 3>() = wx;
  X.topRightCorner<3, 3>() = ux;
  X.bottomRightCorner<3, 3>() = wx;
  return X;
}

// The 6x6 matrix of v -> v x* h for a fixed force h = (f; n): [0 -[f]x; -[f]x -[n]x].
SpatialMatrix force_cross_bar_matrix(const Spatial& h) {
  SpatialMatrix X = SpatialMatrix::Zero();
  Eigen::Matrix3d fx, nx;
  fx << 0.0, -h[2], h[1], h[2], 0.0, -h[0], -h[1], h[0], 0.0;
  nx << 0.0, -h[5], h[4], h[5], 0.0, -h[3], -h[4], h[3], 0.0;
  X.topRightCorner<3, 3>() = -fx;
  X.bottomLeftCorner<3, 3>() = -fx;
  X.bottomRightCorner<3, 3>() = -nx;
  return X;
}

}  // namespace

const JointMatrix& coriolis_matrix(const Model& model, Data& data, const JointVector& q,
                                   const JointVector& qdot) {
  assert(qdot.size() == model.nq() && "coriolis_matrix: qdot has the wrong size");
  const int n = model.nq();
  forward_kinematics(model, data, q);
  // Base-coordinate motion subspaces, body velocities and dS/dt = v x S.
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    const Eigen::Vector3d a = data.axis_world.col(i);
    const Eigen::Vector3d p = data.body_pose[ui].translation();
    Spatial S;
    if (joint.type == JointType::kRevolute) {
      S << p.cross(a), a;
    } else {
      S << a, Eigen::Vector3d::Zero();
    }
    Spatial v = S * qdot[i];
    if (joint.parent >= 0) v += data.world_v.col(joint.parent);
    data.world_S.col(i) = S;
    data.world_v.col(i) = v;
    data.world_Sdot.col(i) = cross_motion(v, S);
  }
  data.C.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    // I_i in base coordinates about the base origin, the spatial inertia of
    // data.cpp with the centre of mass c = T com and the rotational inertia
    // R Ic R^T in base axes: [m 1  -m [c]x; m [c]x  R Ic R^T - m [c]x [c]x].
    const Eigen::Isometry3d& T = data.body_pose[ui];
    const Inertia& in = model.inertias[ui];
    const Eigen::Matrix3d cx = skew(T * in.com);
    SpatialMatrix I;
    I.topLeftCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
    I.topRightCorner<3, 3>() = -in.mass * cx;
    I.bottomLeftCorner<3, 3>() = in.mass * cx;
    I.bottomRightCorner<3, 3>() =
        T.linear() * in.inertia * T.linear().transpose() - in.mass * cx * cx;
    const Spatial v = data.world_v.col(i);
    const SpatialMatrix vx = motion_cross_matrix(v);
    const SpatialMatrix B = 0.5 * (-vx.transpose() * I - I * vx + force_cross_bar_matrix(I * v));
    for (int k = i; k >= 0; k = model.joints[static_cast<std::size_t>(k)].parent) {
      const Spatial F = I * data.world_Sdot.col(k) + B * data.world_S.col(k);
      for (int j = i; j >= 0; j = model.joints[static_cast<std::size_t>(j)].parent) {
        data.C(j, k) += data.world_S.col(j).dot(F);
      }
    }
  }
  return data.C;
}

}  // namespace ganglion
