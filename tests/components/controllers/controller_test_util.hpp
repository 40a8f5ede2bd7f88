#pragma once
/// @file controller_test_util.hpp
/// Helpers of the controllers suites: parameters from joint vectors, the
/// models they sweep over, and gravity from the potential energy by finite
/// differences (forward kinematics only: no RNEA).

#include <string>
#include <vector>

#include "dynamics_test_util.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics_test_util.hpp"
#include "runtime/params.hpp"

namespace ganglion::test {

/// The models every joint-space law is checked on: 7-DoF Panda (URDF) and
/// the RRP course report's robot (DH table).
inline const std::vector<std::string>& controller_model_files() {
  static const std::vector<std::string> files{"panda/panda.urdf", "rrp/rrp_dh.yaml"};
  return files;
}

/// A JointVector as a real-vector parameter value.
inline std::vector<double> to_param(const JointVector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

/// Positive gains, seeded: uniform in [lo, hi] per joint.
inline JointVector random_gains(int n, std::mt19937_64& gen, double lo, double hi) {
  JointVector v(n);
  std::uniform_real_distribution<double> u(lo, hi);
  for (int i = 0; i < n; ++i) v[i] = u(gen);
  return v;
}

/// g(q) = dU/dq by central differences of the potential energy (step 1e-6).
inline JointVector gravity_from_energy(const Model& m, const JointVector& q) {
  Data d(m);
  JointVector g(m.nq());
  const double h = 1e-6;
  for (int i = 0; i < m.nq(); ++i) {
    JointVector qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    g[i] = (fk_potential_energy(m, d, qp) - fk_potential_energy(m, d, qm)) / (2.0 * h);
  }
  return g;
}

}  // namespace ganglion::test
