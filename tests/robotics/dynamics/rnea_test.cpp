// RNEA against the textbook closed form of the planar 2R arm (Siciliano et al.
// 2009, sec. 7.3.2) and the RRP course report's RRP model (with CRBA's B), the Euler-Lagrange
// equations by finite differences of an energy computed from kinematic
// Jacobians (every shipped model and a mixed tree), KDL's ChainIdSolver_RNE on
// the Panda (1e-9), the report's Newton-Euler identities (its sec. 4),
// external wrenches against KDL, and zero allocation.
#include <doctest/doctest.h>

#include <cmath>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "dynamics_test_util.hpp"
#include "kdl_panda.hpp"
#include "kdl_panda_dynamics.hpp"
#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "support/alloc_counter.hpp"

using ganglion::JointVector;
using ganglion::test::max_abs_diff;

TEST_CASE("RNEA equals the closed-form dynamics of the planar 2R arm (Siciliano et al. 2009)") {
  // Derived from L = T - U for two links rotating about parallel z axes, com at
  // distance lc_i along link i, Izz_i about the com, gravity g0 along -y (in the plane):
  //   M11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 c2)
  //   M12 = I2 + m2 (lc2^2 + l1 lc2 c2),      M22 = I2 + m2 lc2^2
  //   h = m2 l1 lc2 s2:  C qdot = (-h (2 qd1 qd2 + qd2^2),  h qd1^2)
  //   g = ((m1 lc1 + m2 l1) g0 c1 + m2 lc2 g0 c12,  m2 lc2 g0 c12)
  // Parameters as in configs/models/planar_2r/planar_2r.urdf.
  const double m1 = 1.0, lc1 = 0.25, I1 = 0.020933333333333334, l1 = 0.5;
  const double m2 = 0.8, lc2 = 0.2, I2 = 0.010746666666666667, g0 = 9.81;
  ganglion::Model m = ganglion::test::load_dynamics_model("planar_2r/planar_2r.urdf");
  m.gravity = Eigen::Vector3d(0.0, -g0, 0.0);
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(600);
  const auto n = ganglion::test::count_or(200);
  for (std::uint64_t k = 0; k < n; ++k) {
    const JointVector q = ganglion::test::random_q(m, gen);
    const JointVector qd = ganglion::test::random_vector(2, gen, 3.0);
    const JointVector qdd = ganglion::test::random_vector(2, gen, 5.0);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
    Eigen::Matrix2d M;
    M(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    M(0, 1) = M(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    M(1, 1) = I2 + m2 * lc2 * lc2;
    const double h = m2 * l1 * lc2 * s2;
    const Eigen::Vector2d Cqd(-h * (2 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]);
    const Eigen::Vector2d g((m1 * lc1 + m2 * l1) * g0 * c1 + m2 * lc2 * g0 * c12,
                            m2 * lc2 * g0 * c12);
    const Eigen::Vector2d expected = M * qdd.head<2>() + Cqd + g;
    CHECK(max_abs_diff(ganglion::rnea(m, d, q, qd, qdd), expected) < 1e-12);
    CHECK(max_abs_diff(ganglion::gravity(m, d, q), g) < 1e-12);
    CHECK(max_abs_diff(ganglion::coriolis_times_qdot(m, d, q, qd), Cqd) < 1e-12);
  }
}

TEST_CASE("RNEA and CRBA equal the RRP course report's closed-form B(q), C(q, qdot), g(q)") {
  // Derived for configs/models/rrp (README there): joints 1 and 2 rotate about
  // parallel horizontal axes (base -y), so the arm moves in the vertical x-z
  // plane with theta measured up from base x; the prismatic joint 3 slides
  // along those axes, so link 3 acts in the plane as a point mass m3 at the
  // end of link 2 plus its inertia Izz3 about the axis, and d3 decouples:
  //   B11 = I1 + m1 lc1^2 + I2 + m2 (a1^2 + lc2^2 + 2 a1 lc2 c2) + I3 + m3 (a1^2 + a2^2 + 2 a1 a2
  //   c2) B12 = I2 + m2 (lc2^2 + a1 lc2 c2) + I3 + m3 (a2^2 + a1 a2 c2) B22 = I2 + m2 lc2^2 + I3 +
  //   m3 a2^2,   B33 = m3,   B13 = B23 = 0 h = (m2 lc2 + m3 a2) a1 s2:  C qdot = (-h (2 qd1 qd2 +
  //   qd2^2), h qd1^2, 0) g = g0 ((m1 lc1 + (m2 + m3) a1) c1 + (m2 lc2 + m3 a2) c12,  (m2 lc2 + m3
  //   a2) c12,  0)
  const double m1 = 3.0, lc1 = 0.25, I1 = 0.064375, a1 = 0.5;
  const double m2 = 2.0, lc2 = 0.2, I2 = 0.027466666666666667, a2 = 0.4;
  const double m3 = 1.0, I3 = 0.00026666666666666668, g0 = 9.81;
  const ganglion::Model m = ganglion::test::load_dynamics_model("rrp/rrp.urdf");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(605);
  const auto n = ganglion::test::count_or(200);
  for (std::uint64_t k = 0; k < n; ++k) {
    const JointVector q = ganglion::test::random_q(m, gen);
    const JointVector qd = ganglion::test::random_vector(3, gen, 2.0);
    const JointVector qdd = ganglion::test::random_vector(3, gen, 5.0);
    const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double c12 = std::cos(q[0] + q[1]);
    Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
    B(0, 0) = I1 + m1 * lc1 * lc1 + I2 + m2 * (a1 * a1 + lc2 * lc2 + 2 * a1 * lc2 * c2) + I3 +
              m3 * (a1 * a1 + a2 * a2 + 2 * a1 * a2 * c2);
    B(0, 1) = B(1, 0) = I2 + m2 * (lc2 * lc2 + a1 * lc2 * c2) + I3 + m3 * (a2 * a2 + a1 * a2 * c2);
    B(1, 1) = I2 + m2 * lc2 * lc2 + I3 + m3 * a2 * a2;
    B(2, 2) = m3;
    const double h = (m2 * lc2 + m3 * a2) * a1 * s2;
    const Eigen::Vector3d Cqd(-h * (2 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0], 0.0);
    const double w2 = m2 * lc2 + m3 * a2;
    const Eigen::Vector3d g(g0 * ((m1 * lc1 + (m2 + m3) * a1) * c1 + w2 * c12), g0 * w2 * c12, 0.0);
    CHECK(max_abs_diff(ganglion::crba(m, d, q), B) < 1e-12);
    CHECK(max_abs_diff(ganglion::gravity(m, d, q), g) < 1e-12);
    CHECK(max_abs_diff(ganglion::coriolis_times_qdot(m, d, q, qd), Cqd) < 1e-12);
    CHECK(max_abs_diff(ganglion::rnea(m, d, q, qd, qdd), B * qdd.head<3>() + Cqd + g) < 1e-11);
  }
}

TEST_CASE("RNEA equals the Euler-Lagrange equations by finite differences on every model") {
  std::uint64_t salt = 610;
  for (const std::string& file : ganglion::test::dynamics_model_files()) {
    CAPTURE(file);
    const ganglion::Model m = ganglion::test::load_dynamics_model(file);
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(++salt);
    for (int k = 0; k < 5; ++k) {
      const JointVector q = ganglion::test::random_q(m, gen, 1e-3);
      const JointVector qd = ganglion::test::random_vector(m.nq(), gen, 1.5);
      const JointVector qdd = ganglion::test::random_vector(m.nq(), gen, 3.0);
      const JointVector expected = ganglion::test::lagrangian_efforts(m, q, qd, qdd);
      const JointVector& tau = ganglion::rnea(m, d, q, qd, qdd);
      CHECK(max_abs_diff(tau, expected) < 1e-5 * (1.0 + expected.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("Panda RNEA equals KDL's ChainIdSolver_RNE to 1e-9") {
  const KDL::Chain chain = ganglion::test::kdl_panda_dynamics_chain();
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  KDL::ChainIdSolver_RNE kdl_rne(chain, KDL::Vector(m.gravity.x(), m.gravity.y(), m.gravity.z()));
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(620);
  const auto n = ganglion::test::count_or(1000);
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau_kdl(7);
  for (std::uint64_t k = 0; k < n; ++k) {
    const JointVector q = ganglion::test::random_q(m, gen);
    const JointVector qd = ganglion::test::random_vector(7, gen, 2.0);
    const JointVector qdd = ganglion::test::random_vector(7, gen, 10.0);
    REQUIRE(kdl_rne.CartToJnt(ganglion::test::to_kdl(q), ganglion::test::to_kdl(qd),
                              ganglion::test::to_kdl(qdd), f_ext, tau_kdl) >= 0);
    CHECK(max_abs_diff(ganglion::rnea(m, d, q, qd, qdd), tau_kdl.data) < 1e-9);
    const JointVector zero = JointVector::Zero(7);
    REQUIRE(kdl_rne.CartToJnt(ganglion::test::to_kdl(q), ganglion::test::to_kdl(zero),
                              ganglion::test::to_kdl(zero), f_ext, tau_kdl) >= 0);
    CHECK(max_abs_diff(ganglion::gravity(m, d, q), tau_kdl.data) < 1e-9);
  }
}

TEST_CASE("Panda RNEA with external wrenches on every link equals KDL's to 1e-9") {
  // KDL takes f_ext per segment in the segment's tip frame about its origin:
  // segment 2i+1 of kdl_panda_dynamics_chain ends at DH frame i+1 = body i.
  const KDL::Chain chain = ganglion::test::kdl_panda_dynamics_chain();
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  KDL::ChainIdSolver_RNE kdl_rne(chain, KDL::Vector(m.gravity.x(), m.gravity.y(), m.gravity.z()));
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(625);
  KDL::JntArray tau_kdl(7);
  ganglion::SpatialColumns f_ext(6, 7);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = ganglion::test::random_q(m, gen);
    const JointVector qd = ganglion::test::random_vector(7, gen, 2.0);
    const JointVector qdd = ganglion::test::random_vector(7, gen, 10.0);
    KDL::Wrenches kf(chain.getNrOfSegments(), KDL::Wrench::Zero());
    for (int i = 0; i < 7; ++i) {
      const JointVector w = ganglion::test::random_vector(6, gen, 5.0);
      f_ext.col(i) = w.head<6>();
      kf[static_cast<std::size_t>(2 * i + 1)] =
          KDL::Wrench(KDL::Vector(w[0], w[1], w[2]), KDL::Vector(w[3], w[4], w[5]));
    }
    REQUIRE(kdl_rne.CartToJnt(ganglion::test::to_kdl(q), ganglion::test::to_kdl(qd),
                              ganglion::test::to_kdl(qdd), kf, tau_kdl) >= 0);
    CHECK(max_abs_diff(ganglion::rnea(m, d, q, qd, qdd, f_ext), tau_kdl.data) < 1e-9);
  }
}

TEST_CASE(
    "Newton-Euler identities: g = NE(q,0,0), C qdot = NE(q,qdot,0) - g, tau affine in qddot") {
  std::uint64_t salt = 630;
  for (const std::string& file : ganglion::test::dynamics_model_files()) {
    CAPTURE(file);
    const ganglion::Model m = ganglion::test::load_dynamics_model(file);
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(++salt);
    const int nq = m.nq();
    const JointVector zero = JointVector::Zero(nq);
    for (int k = 0; k < 20; ++k) {
      const JointVector q = ganglion::test::random_q(m, gen);
      const JointVector qd = ganglion::test::random_vector(nq, gen, 2.0);
      const JointVector qdd = ganglion::test::random_vector(nq, gen, 5.0);
      const JointVector g = ganglion::rnea(m, d, q, zero, zero);
      CHECK(max_abs_diff(ganglion::gravity(m, d, q), g) < 1e-12);
      const JointVector h = ganglion::rnea(m, d, q, qd, zero);
      CHECK(max_abs_diff(ganglion::nonlinear_effects(m, d, q, qd), h) < 1e-12);
      CHECK(max_abs_diff(ganglion::coriolis_times_qdot(m, d, q, qd), h - g) < 1e-11);
      // M columns from NE(q, 0, e_i) - g; then NE(q, qdot, qddot) = M qddot + h.
      ganglion::JointMatrix M(nq, nq);
      for (int i = 0; i < nq; ++i) {
        JointVector e = zero;
        e[i] = 1.0;
        M.col(i) = ganglion::rnea(m, d, q, zero, e) - g;
      }
      const JointVector expected = M * qdd + h;
      CHECK(max_abs_diff(ganglion::rnea(m, d, q, qd, qdd), expected) < 1e-10);
    }
  }
}

TEST_CASE("RNEA, gravity, nonlinear effects and Coriolis do not allocate") {
  if (!ganglion::test::allocation_counting_available()) {
    MESSAGE("allocation counting unavailable in this build");
    return;
  }
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(640);
  const JointVector q = ganglion::test::random_q(m, gen);
  const JointVector qd = ganglion::test::random_vector(7, gen);
  const JointVector qdd = ganglion::test::random_vector(7, gen);
  const ganglion::SpatialColumns f_ext = ganglion::SpatialColumns::Ones(6, 7);
  ganglion::test::AllocationGuard guard;
  ganglion::rnea(m, d, q, qd, qdd);
  ganglion::gravity(m, d, q);
  ganglion::nonlinear_effects(m, d, q, qd);
  ganglion::coriolis_times_qdot(m, d, q, qd);
  ganglion::rnea(m, d, q, qd, qdd, f_ext);
  CHECK(guard.count() == 0);
}
