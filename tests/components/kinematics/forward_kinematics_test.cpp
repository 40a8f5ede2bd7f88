// kinematics.fk: the Panda's known flange pose at q = 0, poses against
// Orocos KDL for random q (URDF and DH models), the twist against central
// finite differences of the published poses, errors, zero allocation.
#include <doctest/doctest.h>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <random>

#include "component_test_util.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/kdl_panda.hpp"
#include "robotics_test_util.hpp"
#include "runtime/errors.hpp"

using namespace ganglion;
using namespace ganglion::test;
using ganglion::components::ForwardKinematics;

namespace {

struct Rig {
  Graph g;
  Source<JointState>* src = nullptr;
  ForwardKinematics* fk = nullptr;
  Sink<Pose>* poses = nullptr;
  Sink<Twist>* twists = nullptr;
  std::vector<JointState> states;  // emitted one per tick, in order

  explicit Rig(const std::string& model) {
    g.add_group({.name = "g", .rate_hz = 1000});
    src = &add_plain<Source<JointState>>(g, "src", "g");
    fk = &make<ForwardKinematics>(
        g, "fk", "g", Params().set("model", model_path(model)).set("frame", std::string("flange")));
    poses = &add_plain<Sink<Pose>>(g, "poses", "g");
    twists = &add_plain<Sink<Twist>>(g, "twists", "g");
    g.connect("src.out", "fk.state");
    g.connect("fk.pose", "poses.in");
    g.connect("fk.twist", "twists.in");
    g.finalize();
    src->fill = [this](const Tick& t, JointState& s) {
      if (t.index >= states.size()) return false;
      s = states[t.index];
      return true;
    };
  }

  void run() {
    DeterministicExecutor exec(g);
    exec.start();
    const RunStatus st = exec.run_for(static_cast<std::int64_t>(states.size()) * 1'000'000);
    exec.stop();
    REQUIRE_FALSE(st.faulted);
    REQUIRE(poses->seen.size() == states.size());
    REQUIRE(twists->seen.size() == states.size());
  }
};

JointState at(const JointVector& q, const JointVector& qdot) {
  JointState s(static_cast<int>(q.size()));
  s.q = q;
  s.qdot = qdot;
  return s;
}

}  // namespace

TEST_CASE("Panda at q = 0: flange at (0.088, 0, 0.926), pointing down") {
  for (const std::string model : {"panda/panda.urdf", "panda/panda_dh.yaml"}) {
    CAPTURE(model);
    Rig rig(model);
    rig.states.push_back(at(JointVector::Zero(7), JointVector::Zero(7)));
    rig.run();
    const Pose& p = rig.poses->seen[0];
    CHECK((p.position - Eigen::Vector3d(0.088, 0.0, 0.926)).norm() < 1e-12);
    // Published Panda home: flange z axis along -z of the base, x along +x.
    const Eigen::Matrix3d R = p.orientation.toRotationMatrix();
    CHECK((R - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm() < 1e-12);
    CHECK(rig.twists->seen[0].linear.norm() == 0.0);
  }
}

TEST_CASE("random q: pose equals KDL; twist equals central differences of the pose") {
  const KDL::Chain chain = kdl_panda_chain();
  KDL::ChainFkSolverPos_recursive kdl_fk(chain);
  for (const std::string model : {"panda/panda.urdf", "panda/panda_dh.yaml"}) {
    CAPTURE(model);
    Rig rig(model);
    const Model& m = rig.fk->model();
    auto gen = test::rng(81);
    std::normal_distribution<double> normal(0.0, 1.0);
    const int samples = 50;
    const double h = 1e-6;  // s of motion along qdot
    std::vector<JointVector> qs, qdots;
    for (int k = 0; k < samples; ++k) {
      const JointVector q = random_q(m, gen, 0.05);
      JointVector qdot(7);
      for (int i = 0; i < 7; ++i) qdot[i] = normal(gen);
      qs.push_back(q);
      qdots.push_back(qdot);
      // Three ticks per sample: q, q + h qdot, q - h qdot.
      rig.states.push_back(at(q, qdot));
      rig.states.push_back(at(q + h * qdot, qdot));
      rig.states.push_back(at(q - h * qdot, qdot));
    }
    rig.run();
    double worst_pose = 0.0, worst_v = 0.0, worst_w = 0.0;
    for (int k = 0; k < samples; ++k) {
      const Pose& p = rig.poses->seen[static_cast<std::size_t>(3 * k)];
      KDL::Frame f;
      REQUIRE(kdl_fk.JntToCart(to_kdl(qs[static_cast<std::size_t>(k)]), f) >= 0);
      const Eigen::Matrix4d T = to_eigen(f);
      worst_pose = std::max(worst_pose, (p.position - T.block<3, 1>(0, 3)).norm());
      worst_pose =
          std::max(worst_pose, (p.orientation.toRotationMatrix() - T.block<3, 3>(0, 0)).norm());
      const Pose& plus = rig.poses->seen[static_cast<std::size_t>(3 * k + 1)];
      const Pose& minus = rig.poses->seen[static_cast<std::size_t>(3 * k + 2)];
      const Eigen::Vector3d v_fd = (plus.position - minus.position) / (2 * h);
      // Base-frame angular velocity: R+ R-^T = exp([w] 2h).
      const Eigen::AngleAxisd d(plus.orientation * minus.orientation.conjugate());
      const Eigen::Vector3d w_fd = d.axis() * d.angle() / (2 * h);
      const Twist& tw = rig.twists->seen[static_cast<std::size_t>(3 * k)];
      worst_v = std::max(worst_v, (tw.linear - v_fd).norm());
      worst_w = std::max(worst_w, (tw.angular - w_fd).norm());
    }
    MESSAGE(model << ": pose vs KDL " << worst_pose << ", linear vs FD " << worst_v
                  << " m/s, angular vs FD " << worst_w << " rad/s");
    CHECK(worst_pose < 1e-12);
    CHECK(worst_v < 1e-7);
    CHECK(worst_w < 1e-7);
  }
}

TEST_CASE("errors: unknown frame, missing file, wrong state size") {
  check_config_error<ForwardKinematics>(
      Params().set("model", model_path("panda/panda.urdf")).set("frame", std::string("hand")),
      "no frame 'hand'");
  check_config_error<ForwardKinematics>(
      Params().set("model", model_path("panda/nope.urdf")).set("frame", std::string("flange")),
      "nope.urdf");
  Rig rig("panda/panda.urdf");
  rig.states.push_back(at(JointVector::Zero(6), JointVector::Zero(6)));
  DeterministicExecutor exec(rig.g);
  exec.start();
  const RunStatus st = exec.run_for(1'000'000);
  exec.stop();
  CHECK(st.faulted);
  CHECK(st.fault.find("wrong number of joints") != std::string::npos);
}

TEST_CASE("no allocation in active ticks") {
  Rig rig("panda/panda.urdf");
  rig.src->fill = [](const Tick& t, JointState& s) {
    s.set_zero(7);
    s.q.setConstant(std::sin(t.time()));
    s.qdot.setConstant(std::cos(t.time()));
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  check_no_allocation(exec, 10'000'000, 1'000'000'000);
  exec.stop();
}
