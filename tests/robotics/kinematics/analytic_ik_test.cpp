// Closed-form IK of the planar 2R and the RRP robot: round trips through the
// forward kinematics of the shipped DH models, both elbow branches, reach limits.
#include <doctest/doctest.h>

#include <cmath>

#include "robotics/kinematics/analytic_ik.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics_test_util.hpp"

using ganglion::test::model_path;

namespace {

double angle_diff(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

}  // namespace

TEST_CASE("analytic 2R IK: both branches reach the tip; one is the original q") {
  const ganglion::Model m = ganglion::load_dh_file(model_path("planar_2r/planar_2r_dh.yaml"));
  ganglion::Data d(m);
  const int tip = m.frame_id("tip");
  auto gen = ganglion::test::rng(110);
  const auto n = ganglion::test::count_or(1000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const Eigen::Vector2d p =
        ganglion::frame_forward_kinematics(m, d, q, tip).translation().head<2>();
    int matches = 0;
    for (auto branch : {ganglion::ElbowBranch::kPositive, ganglion::ElbowBranch::kNegative}) {
      Eigen::Vector2d sol;
      REQUIRE(ganglion::ik_planar_2r(0.5, 0.4, p, branch, sol));
      ganglion::JointVector qs(2);
      qs << sol[0], sol[1];
      const Eigen::Vector2d ps =
          ganglion::frame_forward_kinematics(m, d, qs, tip).translation().head<2>();
      CHECK((ps - p).norm() < 1e-12);
      if (angle_diff(sol[0], q[0]) < 1e-9 && angle_diff(sol[1], q[1]) < 1e-9) ++matches;
    }
    CHECK(matches >= 1);
  }
  Eigen::Vector2d sol;
  CHECK_FALSE(ganglion::ik_planar_2r(0.5, 0.4, Eigen::Vector2d(0.95, 0.0),
                                     ganglion::ElbowBranch::kPositive, sol));
  CHECK_FALSE(ganglion::ik_planar_2r(0.5, 0.4, Eigen::Vector2d(0.05, 0.0),
                                     ganglion::ElbowBranch::kPositive, sol));
  REQUIRE(ganglion::ik_planar_2r(0.5, 0.4, Eigen::Vector2d(0.9, 0.0),
                                 ganglion::ElbowBranch::kNegative, sol));
  CHECK(std::abs(sol[1]) < 1e-12);
}

TEST_CASE("analytic RRP IK (the RRP course report, sec. 1.3) round trip through the DH model") {
  const ganglion::Model m = ganglion::load_dh_file(model_path("rrp/rrp_dh.yaml"));
  ganglion::Data d(m);
  const int tool = m.frame_id("tool");
  auto gen = ganglion::test::rng(111);
  const auto n = ganglion::test::count_or(1000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const Eigen::Vector3d p = ganglion::frame_forward_kinematics(m, d, q, tool).translation();
    const auto branch =
        q[1] >= 0.0 ? ganglion::ElbowBranch::kPositive : ganglion::ElbowBranch::kNegative;
    Eigen::Vector3d sol;
    REQUIRE(ganglion::ik_rrp({}, p, branch, sol));
    CHECK(angle_diff(sol[0], q[0]) < 1e-9);
    CHECK(angle_diff(sol[1], q[1]) < 1e-9);
    CHECK(std::abs(sol[2] - q[2]) < 1e-14);
    ganglion::JointVector qs(3);
    qs << sol[0], sol[1], sol[2];
    CHECK((ganglion::frame_forward_kinematics(m, d, qs, tool).translation() - p).norm() < 1e-12);
  }
}
