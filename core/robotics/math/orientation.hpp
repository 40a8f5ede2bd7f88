#pragma once
/// @file orientation.hpp
/// Euler angles (ZYX roll-pitch-yaw and ZYZ), their angular-velocity maps
/// T(phi), and orientation errors for control. Rotation matrices, unit
/// quaternions and angle-axis themselves are Eigen's; SO(3) exp/log are in lie.hpp.
///
/// Conventions (rotations: Siciliano et al., Robotics: Modelling,
/// Planning and Control, sec. 2.4 and 3.6):
/// - RPY: rpy = (roll, pitch, yaw), R = Rz(yaw) Ry(pitch) Rx(roll), the
///   fixed-axis X-Y-Z sequence; pitch in [-pi/2, pi/2].
/// - ZYZ: zyz = (phi, theta, psi), R = Rz(phi) Ry(theta) Rz(psi); theta in [0, pi].
/// At the singularities (pitch = +-pi/2, theta = 0 or pi) only a sum or a
/// difference of two angles is defined; the conversions then set the first
/// angle to zero.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ganglion {

/// R = Rz(rpy[2]) Ry(rpy[1]) Rx(rpy[0]); rpy (3), rad.
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

/// (roll, pitch, yaw) (3), rad, of a rotation matrix; inverse of rotation_from_rpy.
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R);

/// R = Rz(zyz[0]) Ry(zyz[1]) Rz(zyz[2]); zyz (3), rad.
Eigen::Matrix3d rotation_from_zyz(const Eigen::Vector3d& zyz);

/// (phi, theta, psi) (3), rad, of a rotation matrix; inverse of rotation_from_zyz.
Eigen::Vector3d zyz_from_rotation(const Eigen::Matrix3d& R);

/// T(rpy) (3x3) with omega = T(rpy) d(rpy)/dt; omega in the world frame.
/// Columns: Rz(y)Ry(p) x, Rz(y) y, z. Singular at pitch = +-pi/2 (det = cos(pitch)).
Eigen::Matrix3d rpy_rate_map(const Eigen::Vector3d& rpy);

/// T(zyz) (3x3) with omega = T(zyz) d(zyz)/dt (Siciliano eq. 3.64; the RRP course
/// report, sec. 1.5):
/// [0 -s(phi) c(phi)s(theta); 0 c(phi) s(phi)s(theta); 1 0 c(theta)]. Singular at
/// theta = 0, pi (det = -sin(theta)).
Eigen::Matrix3d zyz_rate_map(const Eigen::Vector3d& zyz);

/// The unit quaternion of R in the hemisphere w >= 0.
Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& R);

/// Orientation error (3), rad, of R with respect to the desired R_d, in the
/// world frame: the rotation vector of R_d R^T, so that so3_exp(e) R = R_d.
/// Exact for any error up to pi; the input of operational-space control laws.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R);

/// Quaternion orientation error (3), dimensionless (Siciliano eq. 3.91):
/// e = eta eps_d - eta_d eps - eps_d x eps, world frame; equals sin(t/2) u for
/// an error of angle t about u. Cheaper than orientation_error, same zero and direction.
Eigen::Vector3d quaternion_error(const Eigen::Quaterniond& q_desired, const Eigen::Quaterniond& q);

}  // namespace ganglion
