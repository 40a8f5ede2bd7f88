// URDF loader: every shipped model's URDF agrees with its DH table (frame
// poses, world inertias, limits); the hand's tree; fixed-joint merging; errors.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"

using ganglion::test::model_path;

namespace {

// Same joint names, same position/velocity/effort limits, and at random q:
// every frame name both models have at the same pose, and every body's com
// and rotational inertia the same in base coordinates.
void check_models_agree(const ganglion::Model& a, const ganglion::Model& b, std::uint64_t salt) {
  REQUIRE(a.nq() == b.nq());
  for (int i = 0; i < a.nq(); ++i) {
    const auto& ja = a.joints[static_cast<std::size_t>(i)];
    const auto& jb = b.joints[static_cast<std::size_t>(i)];
    CHECK(ja.name == jb.name);
    CHECK(ja.type == jb.type);
    CHECK(ja.limits.position_min == doctest::Approx(jb.limits.position_min));
    CHECK(ja.limits.position_max == doctest::Approx(jb.limits.position_max));
    CHECK(ja.limits.velocity == doctest::Approx(jb.limits.velocity));
    CHECK(ja.limits.effort == doctest::Approx(jb.limits.effort));
    CHECK(a.inertias[static_cast<std::size_t>(i)].mass ==
          doctest::Approx(b.inertias[static_cast<std::size_t>(i)].mass));
  }
  ganglion::Data da(a), db(b);
  auto gen = ganglion::test::rng(salt);
  int common = 0;
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(a, gen);
    ganglion::forward_kinematics(a, da, q);
    ganglion::forward_kinematics(b, db, q);
    common = 0;
    for (int f = 0; f < a.nframes(); ++f) {
      const int g = b.find_frame(a.frames[static_cast<std::size_t>(f)].name);
      if (g < 0) continue;
      ++common;
      const double err =
          ganglion::test::max_abs_diff(da.frame_pose[static_cast<std::size_t>(f)].matrix(),
                                       db.frame_pose[static_cast<std::size_t>(g)].matrix());
      CHECK_MESSAGE(err < 1e-12, "frame ", a.frames[static_cast<std::size_t>(f)].name);
    }
    for (int i = 0; i < a.nq(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const auto wa = a.inertias[ui].transformed(da.body_pose[ui]);
      const auto wb = b.inertias[ui].transformed(db.body_pose[ui]);
      CHECK((wa.com - wb.com).norm() < 1e-12);
      CHECK((wa.inertia - wb.inertia).norm() < 1e-12);
    }
  }
  CHECK(common >= 1);
}

}  // namespace

TEST_CASE("shipped models: URDF and DH agree") {
  struct Pair {
    const char* urdf;
    const char* dh;
  };
  std::uint64_t salt = 30;
  for (const Pair p :
       {Pair{"panda/panda.urdf", "panda/panda_dh.yaml"},
        Pair{"planar_2r/planar_2r.urdf", "planar_2r/planar_2r_dh.yaml"},
        Pair{"rrp/rrp.urdf", "rrp/rrp_dh.yaml"}, Pair{"scara/scara.urdf", "scara/scara_dh.yaml"}}) {
    CAPTURE(p.urdf);
    const ganglion::Model u = ganglion::load_urdf_file(model_path(p.urdf));
    const ganglion::Model d = ganglion::load_dh_file(model_path(p.dh));
    check_models_agree(u, d, ++salt);
  }
}

TEST_CASE("Panda URDF: every link frame is the DH frame of the same name") {
  const ganglion::Model u = ganglion::load_urdf_file(model_path("panda/panda.urdf"));
  const ganglion::Model d = ganglion::load_dh_file(model_path("panda/panda_dh.yaml"));
  for (const char* name : {"panda_link1", "panda_link4", "panda_link7", "panda_link8", "flange"}) {
    CHECK(u.find_frame(name) >= 0);
    CHECK(d.find_frame(name) >= 0);
  }
  // Fixed links merge into body 7 as frames, not joints.
  CHECK(u.nq() == 7);
  CHECK(u.frames[static_cast<std::size_t>(u.frame_id("flange"))].body == 6);
}

TEST_CASE("planar hand: a branching tree with fingertips where the lengths put them") {
  const ganglion::Model m = ganglion::load_urdf_file(model_path("planar_hand/planar_hand.urdf"));
  REQUIRE(m.nq() == 6);
  CHECK(m.joints[0].parent == -1);
  CHECK(m.joints[1].parent == 0);
  CHECK(m.joints[3].parent == -1);  // the second finger starts again at the palm
  CHECK(m.joints[5].parent == 4);
  ganglion::Data d(m);
  ganglion::JointVector q = ganglion::JointVector::Zero(6);
  ganglion::forward_kinematics(m, d, q);
  const auto tip = [&](const char* n) {
    return d.frame_pose[static_cast<std::size_t>(m.frame_id(n))].translation();
  };
  CHECK((tip("left_tip") - Eigen::Vector3d(0.17, 0.03, 0.0)).norm() < 1e-15);
  CHECK((tip("right_tip") - Eigen::Vector3d(0.17, -0.03, 0.0)).norm() < 1e-15);
  // Curl the left finger's first joint by 90 degrees: its tip goes to (0.05, 0.15).
  q[0] = M_PI / 2;
  ganglion::forward_kinematics(m, d, q);
  CHECK((tip("left_tip") - Eigen::Vector3d(0.05, 0.15, 0.0)).norm() < 1e-15);
  CHECK((tip("right_tip") - Eigen::Vector3d(0.17, -0.03, 0.0)).norm() < 1e-15);
}

TEST_CASE("URDF loader: fixed-joint inertia merge and errors") {
  const std::string xml = R"(<robot name="m">
  <link name="base"/>
  <joint name="j" type="continuous"><parent link="base"/><child link="a"/><axis xyz="1 0 0"/></joint>
  <link name="a"><inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 2 0"/></joint>
  <link name="b"><inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>)";
  const ganglion::Model m = ganglion::load_urdf_string(xml);
  REQUIRE(m.nq() == 1);
  CHECK(m.axis_kind[0] == ganglion::AxisKind::kX);
  CHECK(std::isinf(m.joints[0].limits.position_max));
  CHECK(m.inertias[0].mass == 2.0);
  CHECK((m.inertias[0].com - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
  CHECK(m.inertias[0].inertia(0, 0) == doctest::Approx(2.0));  // 2 x 1 kg at 1 m
  CHECK_THROWS_WITH_AS(ganglion::load_urdf_string("<robot>", "x.urdf"),
                       "x.urdf: not a valid URDF (urdfdom could not parse it)", std::runtime_error);
  std::string floating = xml;
  floating.replace(floating.find("continuous"), 10, "floating");
  CHECK_THROWS_AS(ganglion::load_urdf_string(floating), std::runtime_error);
  CHECK_THROWS_AS(ganglion::load_urdf_file("/nonexistent.urdf"), std::runtime_error);
}
