#pragma once
/// @file analytical_jacobian.hpp
/// Analytical Jacobian for Euler-angle orientation: the rows of d(x, phi)/dq.
///
/// With omega = T(phi) phidot (orientation.hpp), J = T_A(phi) J_A and
///   J_A = [ I 0 ; 0 T(phi)^-1 ] J        (the RRP course report, sec. 1.5; Siciliano eq. 3.66)
/// for phi the ZYX roll-pitch-yaw or the ZYZ angles of the frame's rotation.
/// Singular where T(phi) is: pitch = +-pi/2 (RPY), theta = 0 or pi (ZYZ).

#include <Eigen/Core>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"

namespace ganglion {

/// Which Euler angles parametrize the orientation.
enum class EulerConvention {
  kRpy,  ///< (roll, pitch, yaw), R = Rz(yaw) Ry(pitch) Rx(roll)
  kZyz,  ///< (phi, theta, psi), R = Rz(phi) Ry(theta) Rz(psi)
};

/// Analytical Jacobian (6 x nq) of frame `frame` into data.J_analytic, from
/// the body poses of the last forward kinematics (also overwrites data.J with
/// the geometric one). Returns data.J_analytic. At a representation
/// singularity the angular rows are not finite (no exception: check
/// |cos(pitch)| or |sin(theta)| first). No allocation.
const Jacobian& analytical_jacobian(const Model& model, Data& data, int frame,
                                    EulerConvention convention);

}  // namespace ganglion
