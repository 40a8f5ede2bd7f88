// The Coriolis matrix: C qdot equals RNEA's Coriolis efforts, C equals the
// Christoffel-symbol matrix built from finite differences of CRBA's M, and
// Mdot - 2C is skew-symmetric, on every model; zero allocation.
#include <doctest/doctest.h>

#include <vector>

#include "dynamics_test_util.hpp"
#include "robotics/dynamics/coriolis_matrix.hpp"
#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "support/alloc_counter.hpp"

using ganglion::JointMatrix;
using ganglion::JointVector;
using ganglion::test::max_abs_diff;

TEST_CASE("Coriolis matrix: C qdot, Christoffel symbols of M, Mdot - 2C skew-symmetric") {
  std::uint64_t salt = 1000;
  for (const std::string& file : ganglion::test::dynamics_model_files()) {
    CAPTURE(file);
    const ganglion::Model m = ganglion::test::load_dynamics_model(file);
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(++salt);
    const int n = m.nq();
    for (int k = 0; k < 10; ++k) {
      const JointVector q = ganglion::test::random_q(m, gen, 1e-3);
      const JointVector qd = ganglion::test::random_vector(n, gen, 2.0);
      const JointMatrix C = ganglion::coriolis_matrix(m, d, q, qd);
      const JointVector Cqd = ganglion::coriolis_times_qdot(m, d, q, qd);
      CHECK(max_abs_diff(C * qd, Cqd) < 1e-10 * (1.0 + Cqd.cwiseAbs().maxCoeff()));
      // dM/dq_k by central differences, then c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i).
      const double h = 1e-6;
      std::vector<JointMatrix> dM(static_cast<std::size_t>(n));
      for (int c = 0; c < n; ++c) {
        JointVector qp = q, qm = q;
        qp[c] += h;
        qm[c] -= h;
        const JointMatrix Mp = ganglion::crba(m, d, qp);
        dM[static_cast<std::size_t>(c)] = (Mp - ganglion::crba(m, d, qm)) / (2.0 * h);
      }
      JointMatrix christoffel = JointMatrix::Zero(n, n);
      JointMatrix Mdot = JointMatrix::Zero(n, n);
      for (int c = 0; c < n; ++c) Mdot += dM[static_cast<std::size_t>(c)] * qd[c];
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          for (int c = 0; c < n; ++c) {
            const auto uc = static_cast<std::size_t>(c);
            const auto uj = static_cast<std::size_t>(j);
            const auto ui = static_cast<std::size_t>(i);
            christoffel(i, j) += 0.5 * (dM[uc](i, j) + dM[uj](i, c) - dM[ui](j, c)) * qd[c];
          }
        }
      }
      CHECK(max_abs_diff(C, christoffel) < 1e-7);
      const JointMatrix N = Mdot - 2.0 * C;
      CHECK(max_abs_diff(N, -N.transpose()) < 1e-7);
    }
  }
}

TEST_CASE("The Coriolis matrix does not allocate") {
  if (!ganglion::test::allocation_counting_available()) {
    MESSAGE("allocation counting unavailable in this build");
    return;
  }
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(1010);
  const JointVector q = ganglion::test::random_q(m, gen);
  const JointVector qd = ganglion::test::random_vector(7, gen);
  ganglion::test::AllocationGuard guard;
  ganglion::coriolis_matrix(m, d, q, qd);
  CHECK(guard.count() == 0);
}
