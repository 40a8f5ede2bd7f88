#pragma once
/// @file rnea.hpp
/// Inverse dynamics by the recursive Newton-Euler algorithm, O(n) on the joint tree.
///
///   tau = M(q) qddot + C(q, qdot) qdot + g(q)
///
/// (Newton-Euler, Siciliano et al. 2009, ch. 7; the RRP course report, sec. 4;
/// Featherstone, "Rigid Body Dynamics Algorithms", Table 5.1). Rigid bodies
/// plus the reflected rotor
/// inertia k_r^2 I_m qddot of each JointDrive; friction is separate
/// (joint_friction.hpp: add its efforts to these).
/// The RRP course report's identities (sec. 4) hold by construction and are tested:
///   g(q) = NE(q, 0, 0),  C qdot = NE(q, qdot, 0) - g,  M e_i = NE(q, 0, e_i) - g.
///
/// Real-time safe: no allocation, no exceptions; vectors must have nq entries
/// (debug asserts). Every function writes data.tau and returns it.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Joint efforts (nq), N*m or N, that give qddot (nq), rad/s^2 or m/s^2, at
/// q (nq), rad or m, and qdot (nq), rad/s or m/s, under model.gravity.
const JointVector& rnea(const Model& model, Data& data, const JointVector& q,
                        const JointVector& qdot, const JointVector& qddot);

/// The same with external wrenches: f_ext.col(i) (6) is the wrench the
/// environment exerts on body i, in body i's coordinates about its origin,
/// (force; torque), N; N*m. tau then balances them too (tau = ... - J^T f_ext).
const JointVector& rnea(const Model& model, Data& data, const JointVector& q,
                        const JointVector& qdot, const JointVector& qddot,
                        const SpatialColumns& f_ext);

/// Gravity efforts g(q) (nq), N*m or N: rnea(q, 0, 0).
const JointVector& gravity(const Model& model, Data& data, const JointVector& q);

/// Nonlinear effects h = C(q, qdot) qdot + g(q) (nq), N*m or N: rnea(q, qdot, 0).
const JointVector& nonlinear_effects(const Model& model, Data& data, const JointVector& q,
                                     const JointVector& qdot);

/// Coriolis and centrifugal efforts C(q, qdot) qdot (nq), N*m or N: rnea(q, qdot, 0) without
/// gravity.
const JointVector& coriolis_times_qdot(const Model& model, Data& data, const JointVector& q,
                                       const JointVector& qdot);

}  // namespace ganglion
