#pragma once
/// @file inertia.hpp
/// Rigid-body inertia: mass, centre of mass, rotational inertia about the centre of mass.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ganglion {

/// Inertial parameters of one rigid body, expressed in that body's frame.
/// The ten parameters that RNEA/CRBA/ABA and their identification use.
struct Inertia {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass in the body frame (3), m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the com, body axes (3x3), kg*m^2

  /// The same body seen from another frame: `T` is the pose of this body's
  /// frame in the new frame; the com moves, the tensor rotates (R I R^T).
  Inertia transformed(const Eigen::Isometry3d& T) const;

  /// The inertia of two bodies rigidly joined, both expressed in the same frame:
  /// masses add, the com is the mass-weighted mean, tensors move to it by the
  /// parallel-axis (Steiner) theorem, I_c = I + m ([r]^T [r]) with r = com - c.
  static Inertia combine(const Inertia& a, const Inertia& b);
};

}  // namespace ganglion
