// Forward kinematics against Orocos KDL (Panda, built from the DH table by
// KDL's own frames), single-frame FK against all-frame FK, zero allocation.
#include <doctest/doctest.h>

#include <kdl/chainfksolverpos_recursive.hpp>

#include "kdl_panda.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"
#include "support/alloc_counter.hpp"

using ganglion::test::model_path;

TEST_CASE("Panda FK equals KDL to 1e-12 (URDF and DH models, every link)") {
  const KDL::Chain chain = ganglion::test::kdl_panda_chain();
  KDL::ChainFkSolverPos_recursive kdl_fk(chain);
  for (const char* file : {"panda/panda.urdf", "panda/panda_dh.yaml"}) {
    CAPTURE(file);
    const std::string path = model_path(file);
    const ganglion::Model m =
        path.ends_with(".urdf") ? ganglion::load_urdf_file(path) : ganglion::load_dh_file(path);
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(40);
    const auto n = ganglion::test::count_or(500);
    for (std::uint64_t k = 0; k < n; ++k) {
      const ganglion::JointVector q = ganglion::test::random_q(m, gen);
      ganglion::forward_kinematics(m, d, q);
      const KDL::JntArray qk = ganglion::test::to_kdl(q);
      KDL::Frame f;
      REQUIRE(kdl_fk.JntToCart(qk, f) >= 0);
      const auto& flange = d.frame_pose[static_cast<std::size_t>(m.frame_id("flange"))];
      CHECK(ganglion::test::max_abs_diff(flange.matrix(), ganglion::test::to_eigen(f)) < 1e-12);
      // Every link: KDL's first k segments end at joint k's frame before its motion,
      // F_k Rz(-q_k) Tz(-d_k) with F_k our DH link frame k (modified DH, d as published).
      const double dk[7] = {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
      for (int k = 1; k <= 7; ++k) {
        REQUIRE(kdl_fk.JntToCart(qk, f, k) >= 0);
        std::string link = "panda_link";
        link += std::to_string(k);  // (not operator+: GCC 12 -Wrestrict false positive)
        const Eigen::Isometry3d ours = d.frame_pose[static_cast<std::size_t>(m.frame_id(link))] *
                                       Eigen::Translation3d(0.0, 0.0, -dk[k - 1]) *
                                       Eigen::AngleAxisd(-q[k - 1], Eigen::Vector3d::UnitZ());
        CHECK(ganglion::test::max_abs_diff(ours.matrix(), ganglion::test::to_eigen(f)) < 1e-12);
      }
    }
  }
}

TEST_CASE("frame_forward_kinematics equals the frame of a full sweep") {
  const ganglion::Model m = ganglion::load_urdf_file(model_path("planar_hand/planar_hand.urdf"));
  ganglion::Data full(m), one(m);
  auto gen = ganglion::test::rng(41);
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    ganglion::forward_kinematics(m, full, q);
    for (int f = 0; f < m.nframes(); ++f) {
      const auto& T = ganglion::frame_forward_kinematics(m, one, q, f);
      CHECK(ganglion::test::max_abs_diff(
                T.matrix(), full.frame_pose[static_cast<std::size_t>(f)].matrix()) == 0.0);
    }
  }
}

TEST_CASE("general-axis joints: FK equals an explicit AngleAxis product") {
  ganglion::Model m;
  m.name = "skew";
  ganglion::Joint j;
  j.name = "a";
  j.axis = Eigen::Vector3d(1.0, 2.0, 3.0).normalized();
  j.placement.translation() = Eigen::Vector3d(0.1, 0.0, 0.2);
  m.add_joint(j, {}, "l1");
  ganglion::Joint j2 = j;
  j2.name.back() = 'b';
  j2.parent = 0;
  j2.type = ganglion::JointType::kPrismatic;
  j2.axis = Eigen::Vector3d(0.0, 1.0, 1.0).normalized();
  m.add_joint(j2, {}, "l2");
  ganglion::Data d(m);
  ganglion::JointVector q(2);
  q << 0.7, 0.3;
  ganglion::forward_kinematics(m, d, q);
  const Eigen::Isometry3d T1 = Eigen::Translation3d(0.1, 0.0, 0.2) *
                               Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized());
  const Eigen::Isometry3d T2 =
      T1 * Eigen::Translation3d(0.1, 0.0, 0.2) *
      Eigen::Translation3d(0.3 * Eigen::Vector3d(0.0, 1.0, 1.0).normalized());
  CHECK(ganglion::test::max_abs_diff(d.frame_pose[1].matrix(), T2.matrix()) < 1e-15);
}

TEST_CASE("forward kinematics allocates nothing") {
  if (!ganglion::test::allocation_counting_available()) {
    MESSAGE("allocation counting unavailable in this build");
    return;
  }
  const ganglion::Model m = ganglion::load_urdf_file(model_path("panda/panda.urdf"));
  ganglion::Data d(m);
  const ganglion::JointVector q = ganglion::JointVector::Constant(7, 0.3);
  const int flange = m.frame_id("flange");
  ganglion::test::AllocationGuard guard;
  ganglion::forward_kinematics(m, d, q);
  ganglion::frame_forward_kinematics(m, d, q, flange);
  CHECK(guard.count() == 0);
}
