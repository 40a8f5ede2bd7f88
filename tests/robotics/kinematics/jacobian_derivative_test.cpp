// Jdot*qdot against central differences of the Jacobian along qdot and
// against KDL's ChainJntToJacDotSolver; analytical Jacobians against finite
// differences of the Euler angles; manipulability against the 2R closed form
// and an SVD. Zero allocation.
#include <doctest/doctest.h>

#include <kdl/chainjnttojacdotsolver.hpp>

#include <Eigen/SVD>

#include "kdl_panda.hpp"
#include "robotics/kinematics/analytical_jacobian.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/kinematics/jacobian_derivative.hpp"
#include "robotics/kinematics/manipulability.hpp"
#include "robotics/math/orientation.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"
#include "support/alloc_counter.hpp"

using ganglion::test::model_path;

namespace {

ganglion::Model load(const std::string& file) {
  const std::string path = model_path(file);
  return path.ends_with(".urdf") ? ganglion::load_urdf_file(path) : ganglion::load_dh_file(path);
}

}  // namespace

TEST_CASE("Jdot qdot equals d/dt J(q + t qdot) qdot by central differences; twist = J qdot") {
  std::uint64_t salt = 70;
  for (const char* file : {"panda/panda.urdf", "rrp/rrp_dh.yaml", "scara/scara_dh.yaml",
                           "planar_hand/planar_hand.urdf", "mixed"}) {
    CAPTURE(file);
    const ganglion::Model m =
        std::string(file) == "mixed" ? ganglion::test::mixed_test_model() : load(file);
    ganglion::Data d(m), fd(m);
    auto gen = ganglion::test::rng(++salt);
    for (int k = 0; k < 30; ++k) {
      const ganglion::JointVector q = ganglion::test::random_q(m, gen, 0.01);
      const ganglion::JointVector qd = ganglion::test::random_vector(m.nq(), gen, 1.5);
      const int frame = static_cast<int>(gen() % static_cast<std::uint64_t>(m.nframes()));
      const auto bias = ganglion::frame_jdot_qdot(m, d, q, qd, frame);
      const double h = 1e-6;
      const ganglion::JointVector qp = q + h * qd, qm = q - h * qd;
      const ganglion::Jacobian Jp = ganglion::compute_frame_jacobian(m, fd, qp, frame);
      const ganglion::Jacobian Jm = ganglion::compute_frame_jacobian(m, fd, qm, frame);
      const Eigen::Matrix<double, 6, 1> expected = (Jp - Jm) * qd / (2.0 * h);
      CHECK(ganglion::test::max_abs_diff(bias, expected) < 1e-7);
      const ganglion::Jacobian J = ganglion::compute_frame_jacobian(m, fd, q, frame);
      CHECK(ganglion::test::max_abs_diff(d.twist, J * qd) < 1e-13);
    }
  }
}

TEST_CASE("Panda Jdot qdot equals KDL's ChainJntToJacDotSolver") {
  const KDL::Chain chain = ganglion::test::kdl_panda_chain();
  KDL::ChainJntToJacDotSolver kdl_jdot(chain);
  kdl_jdot.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);
  const ganglion::Model m = load("panda/panda_dh.yaml");
  ganglion::Data d(m);
  const int flange = m.frame_id("flange");
  auto gen = ganglion::test::rng(80);
  const auto n = ganglion::test::count_or(300);
  for (std::uint64_t k = 0; k < n; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const ganglion::JointVector qd = ganglion::test::random_vector(7, gen, 2.0);
    const auto& bias = ganglion::frame_jdot_qdot(m, d, q, qd, flange);
    KDL::JntArrayVel qv(7);
    qv.q = ganglion::test::to_kdl(q);
    qv.qdot = ganglion::test::to_kdl(qd);
    KDL::Twist t;
    REQUIRE(kdl_jdot.JntToJacDot(qv, t) >= 0);
    Eigen::Matrix<double, 6, 1> kdl;
    kdl << t.vel.x(), t.vel.y(), t.vel.z(), t.rot.x(), t.rot.y(), t.rot.z();
    CHECK(ganglion::test::max_abs_diff(bias, kdl) < 1e-12);
  }
}

TEST_CASE("analytical Jacobians equal finite differences of RPY and ZYZ angles") {
  const ganglion::Model m = load("panda/panda.urdf");
  ganglion::Data d(m), fd(m);
  const int flange = m.frame_id("flange");
  auto gen = ganglion::test::rng(90);
  int checked = 0;
  for (int k = 0; k < 200 && checked < 100; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen, 0.01);
    for (auto conv : {ganglion::EulerConvention::kRpy, ganglion::EulerConvention::kZyz}) {
      auto angles = [&](const ganglion::JointVector& x) {
        const Eigen::Matrix3d R = ganglion::frame_forward_kinematics(m, fd, x, flange).linear();
        return conv == ganglion::EulerConvention::kRpy ? ganglion::rpy_from_rotation(R)
                                                       : ganglion::zyz_from_rotation(R);
      };
      const Eigen::Vector3d phi = angles(q);
      // Stay clear of the representation singularity and the +-pi wrap of the angles.
      const bool singular = conv == ganglion::EulerConvention::kRpy
                                ? std::abs(std::cos(phi[1])) < 0.1
                                : std::abs(std::sin(phi[1])) < 0.1;
      if (singular || (phi.cwiseAbs().array() > 3.0).any()) continue;
      ganglion::forward_kinematics(m, d, q);
      const ganglion::Jacobian& JA = ganglion::analytical_jacobian(m, d, flange, conv);
      const double h = 1e-6;
      for (int i = 0; i < 7; ++i) {
        ganglion::JointVector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Vector3d dphi = (angles(qp) - angles(qm)) / (2.0 * h);
        CHECK((JA.col(i).tail<3>() - dphi).norm() < 1e-7);
        CHECK((JA.col(i).head<3>() - d.J.col(i).head<3>()).norm() == 0.0);
      }
      ++checked;
    }
  }
  CHECK(checked >= 50);
}

TEST_CASE("manipulability: planar 2R a1 a2 |sin q2|; smallest singular value = SVD") {
  const ganglion::Model m = load("planar_2r/planar_2r_dh.yaml");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(100);
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const ganglion::Jacobian& J = ganglion::compute_frame_jacobian(m, d, q, m.frame_id("tip"));
    CHECK(ganglion::manipulability(J, 2) ==
          doctest::Approx(0.5 * 0.4 * std::abs(std::sin(q[1]))).epsilon(1e-12));
  }
  const ganglion::Model p = load("panda/panda.urdf");
  ganglion::Data dp(p);
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(p, gen);
    const ganglion::Jacobian& J = ganglion::compute_frame_jacobian(p, dp, q, p.frame_id("flange"));
    const Eigen::MatrixXd Jd = J;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd);
    CHECK(ganglion::smallest_singular_value(J) ==
          doctest::Approx(svd.singularValues().minCoeff()).epsilon(1e-9));
    CHECK(ganglion::manipulability(J) ==
          doctest::Approx(svd.singularValues().prod()).epsilon(1e-9));
  }
}

TEST_CASE("Jdot qdot, analytical Jacobian and manipulability allocate nothing") {
  if (!ganglion::test::allocation_counting_available()) return;
  const ganglion::Model m = load("panda/panda.urdf");
  ganglion::Data d(m);
  const ganglion::JointVector q = ganglion::JointVector::Constant(7, 0.4);
  const ganglion::JointVector qd = ganglion::JointVector::Constant(7, 0.5);
  const int flange = m.frame_id("flange");
  ganglion::test::AllocationGuard guard;
  ganglion::frame_jdot_qdot(m, d, q, qd, flange);
  ganglion::analytical_jacobian(m, d, flange, ganglion::EulerConvention::kZyz);
  double w = ganglion::manipulability(d.J) + ganglion::smallest_singular_value(d.J);
  CHECK(guard.count() == 0);
  CHECK(w > 0.0);
}
