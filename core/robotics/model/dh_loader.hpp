#pragma once
/// @file dh_loader.hpp
/// Builds a Model from a Denavit-Hartenberg table written in YAML, in the
/// standard (Denavit-Hartenberg / Siciliano, as in the RRP course report) or the
/// modified (Craig; Franka's documentation) convention.
///
///   standard: A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), joint i moves about z_{i-1}
///   modified: A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i), joint i moves about z_i
/// In both, row i holds the parameters on that row of the published table
/// (for modified, the a and alpha written on row i are a_{i-1}, alpha_{i-1}).
/// Revolute: theta_i = q_i + theta (the row's offset). Prismatic: d_i = q_i + d,
/// so the RRP course report's "l3 + d3*" is `d: l3` on a prismatic row.
///
/// File format (angles in rad; a number or "pi", "-pi/2", "2*pi/3"; lengths in m):
/// ```yaml
/// name: rrp
/// convention: standard            # or modified
/// gravity: [0, 0, -9.81]          # optional, base frame, m/s^2
/// base: {dh: {a: 0, alpha: pi/2, d: 0.5, theta: 0}}   # or {xyz: [..], rpy: [..]}; optional
/// joints:
///   - {name: joint1, link: link1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0,
///      limits: {lower: -3, upper: 3, velocity: 2, acceleration: 10, jerk: 1000, effort: 50},
///      inertial: {mass: 2, com: [x, y, z], inertia: [ixx, iyy, izz, ixy, ixz, iyz]},
///      drive: {rotor_inertia: 1e-4, gear_ratio: 100, viscous: 0.1, coulomb: 0.2,
///              sigmoid_amplitude: 0.5, sigmoid_offset: 0.04, sigmoid_steepness: 5.1}}
/// frames:                         # optional extra frames, fixed to a named frame
///   - {name: flange, parent: link7, dh: {a: 0, alpha: 0, d: 0.107, theta: 0}}  # or xyz/rpy
/// ```
/// The com and inertia are expressed in DH link frame i (the frame the row
/// ends in). Each joint's link frame is a Model frame named `link`; in the
/// standard convention the joint's own body frame (on axis z_{i-1}) is also
/// a frame, named `<joint name>_axis`.

#include <string>

#include "robotics/model/model.hpp"

namespace ganglion {

/// Loads a DH model from a YAML file. Throws std::runtime_error naming the
/// file and the offending key on any error.
Model load_dh_file(const std::string& path);

/// Loads a DH model from YAML text; `origin` names it in error messages.
Model load_dh_string(const std::string& yaml, const std::string& origin = "<string>");

}  // namespace ganglion
