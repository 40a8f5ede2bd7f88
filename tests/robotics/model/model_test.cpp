// Model construction rules, error messages, and Inertia algebra against
// hand-computed values.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"

namespace {

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

ganglion::Model two_joint_model() {
  ganglion::Model m;
  m.name = "toy";
  ganglion::Joint j;
  j.name = "j1";
  m.add_joint(j, {}, "l1");
  j.name = "j2";
  j.parent = 0;
  j.type = ganglion::JointType::kPrismatic;
  j.axis = Eigen::Vector3d(0.0, 2.0, 0.0);  // normalised by add_joint
  m.add_joint(j, {}, "l2");
  return m;
}

}  // namespace

TEST_CASE("add_joint builds the tree, frames and derived axis kinds") {
  const ganglion::Model m = two_joint_model();
  CHECK(m.nq() == 2);
  CHECK(m.nframes() == 2);
  CHECK(m.frame_id("l2") == 1);
  CHECK(m.frames[1].body == 1);
  CHECK(m.joints[1].axis == Eigen::Vector3d::UnitY());
  CHECK(m.axis_kind[0] == ganglion::AxisKind::kZ);
  CHECK(m.axis_kind[1] == ganglion::AxisKind::kY);
  CHECK(m.joint_id("j2") == 1);
  const ganglion::Data d(m);
  CHECK(d.body_pose.size() == 2);
  CHECK(d.J.cols() == 2);
}

TEST_CASE("configuration errors name the thing, expected and got") {
  ganglion::Model m = two_joint_model();
  ganglion::Joint bad;
  bad.name = "j3";
  bad.parent = 5;
  CHECK(message_of([&] { m.add_joint(bad, {}, "l3"); }).find("parent body 5 does not exist") !=
        std::string::npos);
  bad.parent = 0;
  bad.name = "j1";
  CHECK(message_of([&] { m.add_joint(bad, {}, "l3"); }).find("duplicate joint name") !=
        std::string::npos);
  const std::string size_msg =
      message_of([&] { m.check_joint_vector(ganglion::JointVector::Zero(3), "q"); });
  CHECK(size_msg == "model 'toy': q has 3 entries, the model has 2 joints");
  CHECK(message_of([&] { (void)m.frame_id("nope"); }) == "model 'toy': no frame named 'nope'");
  ganglion::Model other = m;
  ganglion::Joint extra;
  extra.name = "j9";
  other.add_joint(extra, {}, "l9");
  const ganglion::Data small(m);
  CHECK(message_of([&] { ganglion::check_data(other, small); }) ==
        "model 'toy': data has 2 joints and 2 frames, the model 3 joints and 3 frames");
  CHECK(message_of([&] { ganglion::check_data(m, small); }).empty());
}

TEST_CASE("Inertia::combine: two point masses and the parallel-axis theorem") {
  ganglion::Inertia a, b;
  a.mass = 1.0;
  a.com = Eigen::Vector3d(1.0, 0.0, 0.0);
  b.mass = 3.0;
  b.com = Eigen::Vector3d(-1.0, 0.0, 0.0);
  const ganglion::Inertia c = ganglion::Inertia::combine(a, b);
  CHECK(c.mass == 4.0);
  CHECK((c.com - Eigen::Vector3d(-0.5, 0.0, 0.0)).norm() < 1e-15);
  // About the com at x = -0.5: 1 kg at 1.5 m and 3 kg at 0.5 m: Iyy = Izz = 2.25 + 0.75 = 3.
  CHECK(std::abs(c.inertia(1, 1) - 3.0) < 1e-14);
  CHECK(std::abs(c.inertia(2, 2) - 3.0) < 1e-14);
  CHECK(std::abs(c.inertia(0, 0)) < 1e-14);
  // transformed: rotating the body rotates the tensor.
  ganglion::Inertia rod;
  rod.mass = 2.0;
  rod.inertia = Eigen::Vector3d(0.0, 1.0, 1.0).asDiagonal();
  const Eigen::Isometry3d T(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const ganglion::Inertia r = rod.transformed(T);
  CHECK((r.inertia - Eigen::Matrix3d(Eigen::Vector3d(1.0, 0.0, 1.0).asDiagonal())).norm() < 1e-14);
}
