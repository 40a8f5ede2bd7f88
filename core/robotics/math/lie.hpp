#pragma once
/// @file lie.hpp
/// Exponential and logarithm maps of SO(3) and SE(3), and the skew operator.
///
/// Eigen's geometry module gives rotations, quaternions and angle-axis; it has
/// no SE(3) exp/log and its AngleAxis(R) is not written for control errors.
/// Twists are ordered (linear; angular), like the Jacobians of this library.
/// References: Lynch & Park, Modern Robotics, eq. (3.51), (3.61), (3.88),
/// (3.92); Siciliano et al. 2009, ch. 2 (rotations, axis-angle).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ganglion {

/// 6-vector (linear; angular): a twist (m/s; rad/s), a pose error (m; rad),
/// or a spatial acceleration (m/s^2; rad/s^2).
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The skew-symmetric matrix [w]x with [w]x v = w x v.
Eigen::Matrix3d skew(const Eigen::Vector3d& w);

/// Rotation exp([w]x) for a rotation vector w (3), rad: Rodrigues' formula,
/// R = I + sin(t)/t [w]x + (1 - cos(t))/t^2 [w]x^2, t = |w| (Taylor series for small t).
Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w);

/// Rotation vector (3), rad, with |w| in [0, pi], such that so3_exp(w) = R.
/// Goes through the unit quaternion (Shepperd's method in Eigen), so it stays
/// accurate near 0 and near pi, where the trace formula acos((tr R - 1)/2) loses digits.
Eigen::Vector3d so3_log(const Eigen::Matrix3d& R);

/// Rotation vector (3), rad, of a unit quaternion, angle in [0, pi].
Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q);

/// Rigid motion exp of a twist xi = (v; w) (6), (m; rad), with unit time:
/// R = so3_exp(w), p = V(w) v, V = I + (1 - cos t)/t^2 [w]x + (t - sin t)/t^3 [w]x^2.
Eigen::Isometry3d se3_exp(const Vector6d& xi);

/// Twist xi = (v; w) (6), (m; rad), with se3_exp(xi) = T; |w| in [0, pi].
Vector6d se3_log(const Eigen::Isometry3d& T);

}  // namespace ganglion
