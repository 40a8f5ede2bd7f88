#pragma once
/// @file crba.hpp
/// Joint-space mass matrix by the composite rigid body algorithm
/// (Featherstone, "Rigid Body Dynamics Algorithms", Table 6.2).
///
/// Backward sweep, children first, over composite inertias I^c_i (the inertia
/// of the subtree rooted at body i as if it were rigid, body i's coordinates):
///   I^c_i = I_i + sum_{children j} X_j^T I^c_j X_j
///   F = I^c_i S_i,  M_ii = S_i^T F + k_r^2 I_m,
///   then up the ancestors j of i: F = X^T F,  M_ij = M_ji = S_j^T F.
/// The composite inertias are kept as ten parameters (mass, first moment,
/// rotational inertia about the body origin) and moved to the parent with 3x3
/// products, cheaper than the 6x6 X^T I X.
/// M is symmetric positive definite; 1/2 qdot^T M qdot is the kinetic energy
/// (energy.hpp) plus the rotors'. Rows and columns of unrelated branches are 0.
///
/// Real-time safe: no allocation, no exceptions.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// M(q) (nq x nq) at q (nq), rad or m, into data.M (both triangles); returns data.M.
const JointMatrix& crba(const Model& model, Data& data, const JointVector& q);

}  // namespace ganglion
