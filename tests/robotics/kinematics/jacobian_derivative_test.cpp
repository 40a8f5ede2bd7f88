// Jdot*qdot against central differences of the Jacobian along qdot and
// against KDL's ChainJntToJacDotSolver; zero allocation of Jdot*qdot, the
// analytical Jacobian and the manipulability measures.
#include <doctest/doctest.h>

#include <kdl/chainjnttojacdotsolver.hpp>

#include "kdl_panda.hpp"
#include "robotics/kinematics/analytical_jacobian.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/kinematics/jacobian_derivative.hpp"
#include "robotics/kinematics/manipulability.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"
#include "support/alloc_counter.hpp"

using ganglion::test::model_path;

namespace {


}  // namespace

TEST_CASE("Jdot qdot equals d/dt J(q + t qdot) qdot by central differences; twist = J qdot") {
  std::uint64_t salt = 70;
  for (const char* file : {"panda/panda.urdf", "rrp/rrp_dh.yaml", "scara/scara_dh.yaml",
                           "planar_hand/planar_hand.urdf", "mixed"}) {
    CAPTURE(file);
    const ganglion::Model m =
        std::string(file) == "mixed" ? ganglion::test::mixed_test_model() : ganglion::test::load_model(file);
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
  const ganglion::Model m = ganglion::test::load_model("panda/panda_dh.yaml");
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

TEST_CASE("Jdot qdot, analytical Jacobian and manipulability allocate nothing") {
  if (!ganglion::test::allocation_counting_available()) return;
  const ganglion::Model m = ganglion::test::load_model("panda/panda.urdf");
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
