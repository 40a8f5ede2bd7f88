// DH loader: the published Panda check point, the RRP course report's RRP and
// the textbook 2R closed forms, and error messages.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics_test_util.hpp"

using ganglion::test::model_path;

TEST_CASE("Panda DH: q = 0 flange at (0.088, 0, 0.926), limits and inertias loaded") {
  const ganglion::Model m = ganglion::load_dh_file(model_path("panda/panda_dh.yaml"));
  REQUIRE(m.nq() == 7);
  ganglion::Data d(m);
  ganglion::forward_kinematics(m, d, ganglion::JointVector::Zero(7));
  const Eigen::Vector3d p =
      d.frame_pose[static_cast<std::size_t>(m.frame_id("flange"))].translation();
  CHECK((p - Eigen::Vector3d(0.088, 0.0, 0.926)).norm() < 1e-12);
  CHECK(m.joints[3].limits.position_max == doctest::Approx(-0.0698));
  CHECK(m.joints[6].limits.jerk == doctest::Approx(10000));
  CHECK(m.joints[4].limits.effort == doctest::Approx(12));
  CHECK(m.inertias[0].mass == doctest::Approx(4.970684));
  CHECK(m.inertias[6].inertia(0, 2) == doctest::Approx(-0.0011960));
}

TEST_CASE("RRP DH (the RRP course report's Table 1) equals the report's closed-form T_e^b") {
  const ganglion::Model m = ganglion::load_dh_file(model_path("rrp/rrp_dh.yaml"));
  REQUIRE(m.nq() == 3);
  CHECK(m.joints[2].type == ganglion::JointType::kPrismatic);
  const double d0 = 0.5, a1 = 0.5, a2 = 0.4, l3 = 0.2;
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(21);
  for (int k = 0; k < 100; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c12 = std::cos(q[0] + q[1]),
                 s12 = std::sin(q[0] + q[1]);
    // The report's sec. 1.2 (our own product of its four matrices agrees with the printed one).
    Eigen::Matrix4d T;
    T << c12, -s12, 0, a1 * c1 + a2 * c12,  //
        0, 0, -1, -q[2] - l3,               //
        s12, c12, 0, d0 + a1 * s1 + a2 * s12, 0, 0, 0, 1;
    ganglion::forward_kinematics(m, d, q);
    const auto& Te = d.frame_pose[static_cast<std::size_t>(m.frame_id("tool"))];
    CHECK((Te.matrix() - T).norm() < 1e-12);
  }
}

TEST_CASE("planar 2R DH equals x = a1 c1 + a2 c12, y = a1 s1 + a2 s12") {
  const ganglion::Model m = ganglion::load_dh_file(model_path("planar_2r/planar_2r_dh.yaml"));
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(22);
  for (int k = 0; k < 100; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    ganglion::forward_kinematics(m, d, q);
    const auto& T = d.frame_pose[static_cast<std::size_t>(m.frame_id("tip"))];
    CHECK(std::abs(T.translation().x() - (0.5 * std::cos(q[0]) + 0.4 * std::cos(q[0] + q[1]))) <
          1e-14);
    CHECK(std::abs(T.translation().y() - (0.5 * std::sin(q[0]) + 0.4 * std::sin(q[0] + q[1]))) <
          1e-14);
    CHECK(std::abs(Eigen::AngleAxisd(T.linear()).angle() -
                   std::abs(std::remainder(q[0] + q[1], 2 * M_PI))) < 1e-9);
  }
  CHECK((m.gravity - Eigen::Vector3d(0, -9.81, 0)).norm() == 0.0);
}

TEST_CASE("DH loader: angle expressions and errors with file positions") {
  const ganglion::Model m = ganglion::load_dh_string(R"(
name: t
convention: standard
joints:
  - {a: 1, alpha: -pi/2}
  - {a: 1, alpha: 2*pi/4, type: prismatic}
)");
  CHECK(m.nq() == 2);
  CHECK(m.frame_id("link2") >= 0);
  CHECK(m.joints[1].type == ganglion::JointType::kPrismatic);
  auto msg = [](const std::string& yaml) {
    try {
      ganglion::load_dh_string(yaml, "robot.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(msg("name: t\njoints: [{a: 1}]\n").find("missing key 'convention'") != std::string::npos);
  CHECK(msg("convention: craig\njoints: [{a: 1}]\n").find("robot.yaml:1:13: convention must be") ==
        0);
  CHECK(msg("convention: modified\njoints: [{a: one}]\n").find("cannot read 'one'") !=
        std::string::npos);
  CHECK(msg("convention: modified\njoints: [{a: 1, alpah: 2}]\n") ==
        "robot.yaml:2:17: unknown key 'alpah' in a joint (expected one of: name, link, type, a, "
        "alpha, "
        "d, theta, limits, inertial, drive)");
  CHECK(msg("convention: modified\njoints: [{type: helical}]\n")
            .find("type must be revolute or prismatic") != std::string::npos);
  CHECK(msg("convention: modified\njoints: [{inertial: {mass: 1, inertia: [1, 2]}}]\n")
            .find("6 numbers") != std::string::npos);
}
