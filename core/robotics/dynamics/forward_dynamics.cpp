#include "robotics/dynamics/forward_dynamics.hpp"

#include <cassert>

#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/rnea.hpp"

namespace ganglion {

const JointVector& forward_dynamics_cholesky(const Model& model, Data& data, const JointVector& q,
                                             const JointVector& qdot, const JointVector& tau) {
  assert(tau.size() == model.nq() && "forward_dynamics_cholesky: tau has the wrong size");
  data.qddot = tau;  // copied first: tau may be data.tau, which nonlinear_effects overwrites
  crba(model, data, q);
  data.M_llt.compute(data.M);
  assert(data.M_llt.info() == Eigen::Success &&
         "forward_dynamics_cholesky: M not positive definite");
  data.qddot -= nonlinear_effects(model, data, q, qdot);
  data.M_llt.solveInPlace(data.qddot);
  return data.qddot;
}

const JointMatrix& mass_matrix_inverse(const Model& model, Data& data, const JointVector& q) {
  crba(model, data, q);
  data.M_llt.compute(data.M);
  assert(data.M_llt.info() == Eigen::Success && "mass_matrix_inverse: M not positive definite");
  data.M_inv.setIdentity(model.nq(), model.nq());
  data.M_llt.solveInPlace(data.M_inv);
  return data.M_inv;
}

}  // namespace ganglion
