#pragma once
/// @file coriolis_matrix.hpp
/// The Coriolis matrix C(q, qdot) with C qdot = coriolis_times_qdot and
/// Mdot - 2C skew-symmetric (the passivity property, Siciliano et al. 2009, ch. 7, that
/// PD+g, adaptive and passivity-based controllers rely on).
///
/// Among the matrices with C qdot equal to the Coriolis and centrifugal
/// efforts, the Christoffel-symbol one (c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j -
/// dM_jk/dq_i)) is built here without differentiating M, from the bodies'
/// spatial quantities in base coordinates (Echeandia and Wensing, "Numerical
/// methods to compute the Coriolis matrix and Christoffel symbols for rigid-body
/// systems", 2021; Featherstone eqs. 2.31-2.32):
///
///   M = sum_i J_i^T I_i J_i,   dI_i/dt = v_i x* I_i - I_i v_i x,
///   C = sum_i J_i^T (I_i Jdot_i + B_i J_i),
///   B_i = 1/2 (v_i x* I_i - I_i v_i x + (I_i v_i) xbar*),
///
/// where J_i's columns are the ancestors' motion subspaces S_j (base axes, at
/// the base origin), Jdot_i's are v_j x S_j, and (h xbar*) v = v x* h. The
/// first two terms of B_i are symmetric and the third skew, which makes
/// Mdot - 2C = sum (Jdot^T I J - J^T I Jdot) - sum J^T (h xbar*) J skew.
///
/// O(n^2 depth); real-time safe: no allocation, no exceptions.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// C(q, qdot) (nq x nq), N*m*s/rad or N*s/m, into data.C; returns data.C.
/// Runs forward_kinematics (writes data.body_pose and data.frame_pose).
const JointMatrix& coriolis_matrix(const Model& model, Data& data, const JointVector& q,
                                   const JointVector& qdot);

}  // namespace ganglion
