// Geometric Jacobians against KDL (Panda, 1e-12), central finite differences
// of forward kinematics (every shipped model, world and local, points off the
// frame origin), the RRP course report's closed form for the RRP, and zero allocation.
#include <doctest/doctest.h>

#include <kdl/chainjnttojacsolver.hpp>

#include "kdl_panda.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/math/lie.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"
#include "support/alloc_counter.hpp"

using ganglion::test::model_path;

namespace {


// Jacobian of a point fixed to `frame` by central differences of FK:
// linear rows d(p)/dq_i; angular rows the rotation vector of R(q + h e_i) R(q - h e_i)^T / 2h.
ganglion::Jacobian fd_jacobian(const ganglion::Model& m, const ganglion::JointVector& q, int frame,
                               const Eigen::Vector3d& point, double h = 1e-6) {
  ganglion::Data d(m);
  ganglion::Jacobian J(6, m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    ganglion::JointVector qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d Tp = ganglion::frame_forward_kinematics(m, d, qp, frame);
    const Eigen::Isometry3d Tm = ganglion::frame_forward_kinematics(m, d, qm, frame);
    J.col(i).head<3>() = (Tp * point - Tm * point) / (2.0 * h);
    J.col(i).tail<3>() = ganglion::so3_log(Tp.linear() * Tm.linear().transpose()) / (2.0 * h);
  }
  return J;
}

}  // namespace

TEST_CASE("Panda Jacobian equals KDL's to 1e-12") {
  const KDL::Chain chain = ganglion::test::kdl_panda_chain();
  KDL::ChainJntToJacSolver kdl_jac(chain);
  const ganglion::Model m = ganglion::test::load_model("panda/panda.urdf");
  ganglion::Data d(m);
  const int flange = m.frame_id("flange");
  auto gen = ganglion::test::rng(50);
  const auto n = ganglion::test::count_or(500);
  for (std::uint64_t k = 0; k < n; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const ganglion::Jacobian& J = ganglion::compute_frame_jacobian(m, d, q, flange);
    KDL::Jacobian Jk(7);
    REQUIRE(kdl_jac.JntToJac(ganglion::test::to_kdl(q), Jk) >= 0);
    CHECK(ganglion::test::max_abs_diff(J, Jk.data) < 1e-12);
  }
}

TEST_CASE("Jacobians equal finite differences on every shipped model, world and local") {
  std::uint64_t salt = 51;
  for (const char* file : {"panda/panda_dh.yaml", "planar_2r/planar_2r_dh.yaml", "rrp/rrp_dh.yaml",
                           "scara/scara.urdf", "planar_hand/planar_hand.urdf", "mixed"}) {
    CAPTURE(file);
    const ganglion::Model m =
        std::string(file) == "mixed" ? ganglion::test::mixed_test_model() : ganglion::test::load_model(file);
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(++salt);
    for (int k = 0; k < 20; ++k) {
      const ganglion::JointVector q = ganglion::test::random_q(m, gen, 1e-3);
      ganglion::forward_kinematics(m, d, q);
      const int frame = static_cast<int>(gen() % static_cast<std::uint64_t>(m.nframes()));
      const Eigen::Vector3d point(0.03, -0.02, 0.05);
      const ganglion::Jacobian fd = fd_jacobian(m, q, frame, point);
      const ganglion::Jacobian Jw = ganglion::frame_point_jacobian(m, d, frame, point);
      CHECK(ganglion::test::max_abs_diff(Jw, fd) < 1e-8);
      // Local: the same columns in the frame's axes.
      const Eigen::Matrix3d R = d.frame_pose[static_cast<std::size_t>(frame)].linear();
      const ganglion::Jacobian Jl =
          ganglion::frame_point_jacobian(m, d, frame, point, ganglion::ReferenceFrame::kLocal);
      ganglion::Jacobian rotated(6, m.nq());
      rotated.topRows<3>() = R * Jl.topRows<3>();
      rotated.bottomRows<3>() = R * Jl.bottomRows<3>();
      CHECK(ganglion::test::max_abs_diff(rotated, Jw) < 1e-14);
    }
  }
}

TEST_CASE("RRP Jacobian equals the RRP course report's closed form (sec. 1.4)") {
  const ganglion::Model m = ganglion::test::load_model("rrp/rrp_dh.yaml");
  ganglion::Data d(m);
  const double a1 = 0.5, a2 = 0.4;
  auto gen = ganglion::test::rng(60);
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
    Eigen::Matrix<double, 6, 3> expected;
    expected << -a1 * s1 - a2 * s12, -a2 * s12, 0,  //
        0, 0, -1,                                   //
        a1 * c1 + a2 * c12, a2 * c12, 0,            //
        0, 0, 0,                                    //
        0 - 0, 0, 0,                                //
        0, 0, 0;
    // Angular rows: z_0 = z_1 = -y of the base (Rx(pi/2) maps z to -y).
    expected(4, 0) = -1;
    expected(4, 1) = -1;
    const ganglion::Jacobian& J = ganglion::compute_frame_jacobian(m, d, q, m.frame_id("tool"));
    CHECK(ganglion::test::max_abs_diff(J, expected) < 1e-14);
  }
}

TEST_CASE("Jacobian allocates nothing") {
  if (!ganglion::test::allocation_counting_available()) return;
  const ganglion::Model m = ganglion::test::load_model("panda/panda.urdf");
  ganglion::Data d(m);
  const ganglion::JointVector q = ganglion::JointVector::Constant(7, -0.2);
  const int flange = m.frame_id("flange");
  ganglion::test::AllocationGuard guard;
  ganglion::compute_frame_jacobian(m, d, q, flange);
  ganglion::frame_point_jacobian(m, d, flange, Eigen::Vector3d(0, 0, 0.1),
                                 ganglion::ReferenceFrame::kLocal);
  CHECK(guard.count() == 0);
}
