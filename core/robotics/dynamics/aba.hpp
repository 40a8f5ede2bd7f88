#pragma once
/// @file aba.hpp
/// Forward dynamics by the articulated body algorithm, O(n) on the joint tree
/// (Featherstone, "Rigid Body Dynamics Algorithms", Table 7.1):
///
///   qddot = M(q)^-1 (tau - C(q, qdot) qdot - g(q))
///
/// without forming M. Rotor inertia k_r^2 I_m enters as joint armature (added
/// to D_i), the same model RNEA and CRBA use, so aba(rnea(qddot)) = qddot.
/// Cross-checked against forward_dynamics_cholesky (forward_dynamics.hpp).
///
/// Real-time safe: no allocation, no exceptions.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Joint accelerations (nq), rad/s^2 or m/s^2, under efforts tau (nq), N*m or
/// N, at q (nq), rad or m, and qdot (nq), rad/s or m/s, with model.gravity.
/// Writes data.qddot and returns it. tau may alias data.tau.
const JointVector& aba(const Model& model, Data& data, const JointVector& q,
                       const JointVector& qdot, const JointVector& tau);

}  // namespace ganglion
