// The CRBA mass matrix against RNEA columns (every model), KDL's
// ChainDynParam::JntToMass on the Panda (1e-9), symmetry and positive
// definiteness, 1/2 qdot^T M qdot against the kinetic energy from body
// velocities and from the kinematic Jacobians, and zero allocation.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <kdl/chaindynparam.hpp>

#include "dynamics_test_util.hpp"
#include "kdl_panda.hpp"
#include "kdl_panda_dynamics.hpp"
#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/energy.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "support/alloc_counter.hpp"

using ganglion::JointVector;
using ganglion::test::max_abs_diff;

TEST_CASE("CRBA equals the RNEA columns NE(q,0,e_i) - g(q); M symmetric positive definite") {
  std::uint64_t salt = 700;
  for (const std::string& file : ganglion::test::dynamics_model_files()) {
    CAPTURE(file);
    ganglion::Model m = ganglion::test::load_dynamics_model(file);
    // A rotor on every joint, to check that both algorithms add k_r^2 I_m.
    for (auto& j : m.joints) {
      j.drive.rotor_inertia = 1e-4;
      j.drive.gear_ratio = 7.0;
    }
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(++salt);
    const int nq = m.nq();
    const JointVector zero = JointVector::Zero(nq);
    for (int k = 0; k < 50; ++k) {
      const JointVector q = ganglion::test::random_q(m, gen);
      const JointVector g = ganglion::gravity(m, d, q);
      ganglion::JointMatrix columns(nq, nq);
      for (int i = 0; i < nq; ++i) {
        JointVector e = zero;
        e[i] = 1.0;
        columns.col(i) = ganglion::rnea(m, d, q, zero, e) - g;
      }
      const ganglion::JointMatrix& M = ganglion::crba(m, d, q);
      CHECK(max_abs_diff(M, columns) < 1e-12);
      CHECK(max_abs_diff(M, M.transpose()) == 0.0);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
      CHECK(eig.eigenvalues().minCoeff() > 0.0);
    }
  }
}

TEST_CASE("Panda CRBA equals KDL's ChainDynParam::JntToMass to 1e-9") {
  const KDL::Chain chain = ganglion::test::kdl_panda_dynamics_chain();
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  KDL::ChainDynParam kdl_dyn(chain, KDL::Vector(m.gravity.x(), m.gravity.y(), m.gravity.z()));
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(710);
  const auto n = ganglion::test::count_or(1000);
  KDL::JntSpaceInertiaMatrix H(7);
  for (std::uint64_t k = 0; k < n; ++k) {
    const JointVector q = ganglion::test::random_q(m, gen);
    REQUIRE(kdl_dyn.JntToMass(ganglion::test::to_kdl(q), H) >= 0);
    CHECK(max_abs_diff(ganglion::crba(m, d, q), H.data) < 1e-9);
  }
}

TEST_CASE("1/2 qdot^T M qdot equals the kinetic energy; potential energy gives g(q)") {
  std::uint64_t salt = 720;
  for (const std::string& file : ganglion::test::dynamics_model_files()) {
    CAPTURE(file);
    const ganglion::Model m = ganglion::test::load_dynamics_model(file);
    ganglion::Data d(m);
    ganglion::Data d2(m);
    auto gen = ganglion::test::rng(++salt);
    for (int k = 0; k < 20; ++k) {
      const JointVector q = ganglion::test::random_q(m, gen, 1e-3);
      const JointVector qd = ganglion::test::random_vector(m.nq(), gen, 2.0);
      const double T = ganglion::kinetic_energy(m, d, q, qd);
      const double quadratic = 0.5 * qd.dot(ganglion::crba(m, d, q) * qd);
      const double from_jacobians = ganglion::test::jacobian_kinetic_energy(m, d2, q, qd);
      CHECK(std::abs(T - quadratic) < 1e-12 * (1.0 + T));
      CHECK(std::abs(T - from_jacobians) < 1e-12 * (1.0 + T));
      // g(q) = dU/dq, central differences.
      const JointVector& g = ganglion::gravity(m, d, q);
      for (int i = 0; i < m.nq(); ++i) {
        JointVector qp = q, qm = q;
        qp[i] += 1e-6;
        qm[i] -= 1e-6;
        const double dU =
            (ganglion::potential_energy(m, d2, qp) - ganglion::potential_energy(m, d2, qm)) / 2e-6;
        CHECK(std::abs(g[i] - dU) < 1e-6);
      }
    }
  }
}

TEST_CASE("CRBA and the energies do not allocate") {
  if (!ganglion::test::allocation_counting_available()) {
    MESSAGE("allocation counting unavailable in this build");
    return;
  }
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(730);
  const JointVector q = ganglion::test::random_q(m, gen);
  const JointVector qd = ganglion::test::random_vector(7, gen);
  ganglion::test::AllocationGuard guard;
  ganglion::crba(m, d, q);
  ganglion::kinetic_energy(m, d, q, qd);
  ganglion::potential_energy(m, d, q);
  CHECK(guard.count() == 0);
}
