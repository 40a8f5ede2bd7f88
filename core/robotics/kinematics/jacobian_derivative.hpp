#pragma once
/// @file jacobian_derivative.hpp
/// Jdot*qdot: the classical acceleration bias of a frame, so that its
/// (linear; angular) acceleration is J qddot + Jdot qdot.
///
/// Forward recursion of velocities and of accelerations at qddot = 0 (the
/// Newton-Euler forward pass of the RRP course report, sec. 4 / Siciliano eq. 7.107-7.111,
/// in base coordinates). For body i with parent p, axis z_i, r = o_i - o_p:
///   revolute:  w_i = w_p + z_i qd_i,   a_i = a_p + wd_p x r + w_p x (w_p x r),
///              wd_i = wd_p + (w_p x z_i) qd_i,             v_i = v_p + w_p x r
///   prismatic: w_i = w_p,  wd_i = wd_p,  v_i = v_p + w_p x r + z_i qd_i,
///              a_i = a_p + wd_p x r + w_p x (w_p x r) + 2 w_p x z_i qd_i
/// then for the frame's point p_f on body b, r = p_f - o_b:
///   Jdot qdot = [ a_b + wd_b x r + w_b x (w_b x r) ; wd_b ].
/// The result is the time derivative of the kWorldAligned Jacobian times qdot.

#include <Eigen/Core>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"

namespace ganglion {

/// Runs frame_forward_kinematics(q), then the recursion above for the bodies
/// up to body(frame). Writes data.jdot_qdot (6: m/s^2; rad/s^2) and, as a
/// by-product, data.twist = J qdot (6: m/s; rad/s) of the frame origin, both
/// in base axes. Returns data.jdot_qdot. q, qdot: (nq). No allocation.
const Eigen::Matrix<double, 6, 1>& frame_jdot_qdot(const Model& model, Data& data,
                                                   const JointVector& q, const JointVector& qdot,
                                                   int frame);

}  // namespace ganglion
