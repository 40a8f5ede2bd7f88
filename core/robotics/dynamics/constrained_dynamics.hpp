#pragma once
/// @file constrained_dynamics.hpp
/// Forward dynamics under Pfaffian velocity constraints A(q) qdot = 0
/// (Murray, Li, Sastry 1994, sec. 6.1), holonomic or not, by Lagrange
/// multipliers:
///
///   M qddot + h + A^T lambda = tau,   A qddot + Adot qdot = 0
///   lambda = (A M^-1 A^T)^-1 (A M^-1 (tau - h) + Adot qdot)
///   qddot  = M^-1 (tau - h - A^T lambda)
///
/// with h = C qdot + g. The constraint force on the joints is -A^T lambda.
/// The caller supplies A (k x nq) and Adot qdot (k); rows must be independent.
///
/// Real-time safe: no allocation, no exceptions.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Constraint Jacobian A (k x nq, k <= kMaxJoints), inline storage; units of the constraint.
using ConstraintMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;

/// Results and workspace of constrained_forward_dynamics.
struct ConstrainedDynamics {
  JointVector qddot;             ///< constrained accelerations (nq), rad/s^2 or m/s^2
  JointVector lambda;            ///< Lagrange multipliers (k), units of tau / units of A
  JointVector constraint_force;  ///< -A^T lambda, the constraint's joint efforts (nq), N*m or N
  ConstraintMatrix MinvAt;       ///< workspace: M^-1 A^T (nq x k)
  JointMatrix AMinvAt;           ///< workspace: A M^-1 A^T (k x k)
  Eigen::LLT<JointMatrix> llt;   ///< workspace: its Cholesky factor
};

/// Accelerations under tau (nq) at q (nq), qdot (nq) with the constraints A
/// (k x nq) and Adot qdot (k). Runs crba and nonlinear_effects on data
/// (writes data.M, data.M_llt, data.tau = h, data.qddot = unconstrained
/// accelerations). Returns out.qddot. tau may alias data.tau.
const JointVector& constrained_forward_dynamics(const Model& model, Data& data,
                                                const JointVector& q, const JointVector& qdot,
                                                const JointVector& tau, const ConstraintMatrix& A,
                                                const JointVector& Adot_qdot,
                                                ConstrainedDynamics& out);

}  // namespace ganglion
