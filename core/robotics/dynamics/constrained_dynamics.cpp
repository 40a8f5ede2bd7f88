#include "robotics/dynamics/constrained_dynamics.hpp"

#include <cassert>

#include "robotics/dynamics/forward_dynamics.hpp"

namespace ganglion {

const JointVector& constrained_forward_dynamics(const Model& model, Data& data,
                                                const JointVector& q, const JointVector& qdot,
                                                const JointVector& tau, const ConstraintMatrix& A,
                                                const JointVector& Adot_qdot,
                                                ConstrainedDynamics& out) {
  assert(A.cols() == model.nq() && Adot_qdot.size() == A.rows() &&
         "constrained_forward_dynamics: A or Adot qdot has the wrong size");
  // Unconstrained qddot_0 = M^-1 (tau - h); leaves M = L L^T in data.M_llt.
  forward_dynamics_cholesky(model, data, q, qdot, tau);
  // lambda = (A M^-1 A^T)^-1 (A qddot_0 + Adot qdot).
  out.MinvAt = A.transpose();
  data.M_llt.solveInPlace(out.MinvAt);
  out.AMinvAt.noalias() = A * out.MinvAt;
  out.llt.compute(out.AMinvAt);
  assert(out.llt.info() == Eigen::Success && "constrained_forward_dynamics: dependent constraints");
  out.lambda.noalias() = A * data.qddot;
  out.lambda += Adot_qdot;
  out.llt.solveInPlace(out.lambda);
  // qddot = qddot_0 - M^-1 A^T lambda; constraint efforts -A^T lambda.
  out.qddot = data.qddot;
  out.qddot.noalias() -= out.MinvAt * out.lambda;
  out.constraint_force.noalias() = -(A.transpose() * out.lambda);
  return out.qddot;
}

}  // namespace ganglion
