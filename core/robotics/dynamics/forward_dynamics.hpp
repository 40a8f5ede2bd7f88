#pragma once
/// @file forward_dynamics.hpp
/// Forward dynamics through the mass matrix, and its inverse:
///
///   M(q) qddot = tau - h(q, qdot),   h = C qdot + g
///   (Siciliano et al. 2009, ch. 7; the RRP course report, sec. 3)
///
/// M from crba.hpp, h from rnea.hpp, solved by Cholesky (M = L L^T, M is
/// symmetric positive definite). O(n^3) but with small constants; aba.hpp is
/// the O(n) alternative and the two are cross-checked.
///
/// Real-time safe: no allocation, no exceptions (inline-storage matrices).

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Joint accelerations (nq), rad/s^2 or m/s^2, under tau (nq), N*m or N, at q
/// (nq) and qdot (nq). Writes data.M, data.M_llt, data.tau (= h) and
/// data.qddot; returns data.qddot. tau may alias data.tau.
const JointVector& forward_dynamics_cholesky(const Model& model, Data& data, const JointVector& q,
                                             const JointVector& qdot, const JointVector& tau);

/// M(q)^-1 (nq x nq) into data.M_inv via crba and Cholesky; returns data.M_inv.
const JointMatrix& mass_matrix_inverse(const Model& model, Data& data, const JointVector& q);

}  // namespace ganglion
