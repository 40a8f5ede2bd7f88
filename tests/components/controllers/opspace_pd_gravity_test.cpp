// controllers.opspace_pd_gravity: exactly g(q) at zero error and velocity;
// J^T (Kp e + Kd (v_d - v)) + g for a known pose offset (the orientation error
// of R_d = exp(w) R is w); the null-space damping changes tau but makes no task acceleration.
#include <doctest/doctest.h>

#include "component_rig.hpp"
#include "controller_test_util.hpp"
#include "controllers/opspace_pd_gravity.hpp"
#include "robotics/dynamics/aba.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/math/lie.hpp"

using namespace ganglion;
using ganglion::components::OpspacePdGravity;

namespace {

// kKp: the RRP course report, sec. 6.4, with rz/ry raised.
const std::vector<double> kKp{1700, 3000, 1600, 100, 50, 40};
const std::vector<double> kKd{150, 180, 160, 19, 5, 8};

struct Setup {
  std::string file, frame;
};

Params params_for(const Setup& su, double null_damping = 0.0) {
  Params p;
  p.set("model", test::model_path(su.file));
  p.set("frame", su.frame);
  p.set("kp", kKp);
  p.set("kd", kKd);
  p.set("null_damping", null_damping);
  return p;
}

JointVector run(const Params& p, const JointState& s, const CartesianCommand& r) {
  test::Rig<OpspacePdGravity> rig(p);
  auto state = rig.feed<JointState>("state");
  auto ref = rig.feed<CartesianCommand>("reference");
  rig.start();
  rig.push(*state, s);
  rig.push(*ref, r);
  REQUIRE_FALSE(rig.tick().faulted);
  return rig.component().effort.sample().value.tau;
}

CartesianCommand pose_command(const Eigen::Isometry3d& T) {
  CartesianCommand r;
  r.pose.position = T.translation();
  r.pose.orientation = Eigen::Quaterniond(T.linear());
  return r;
}

}  // namespace

TEST_CASE("opspace_pd_gravity: zero error and zero velocity give exactly g(q)") {
  std::uint64_t salt = 400;
  for (const Setup& su : {Setup{"panda/panda.urdf", "flange"}, Setup{"rrp/rrp_dh.yaml", "tool"}}) {
    CAPTURE(su.file);
    const Model m = test::load_model(su.file);
    Data d(m);
    auto gen = test::rng(++salt);
    for (int trial = 0; trial < 10; ++trial) {
      JointState s(m.nq());
      s.q = test::random_q(m, gen, 0.05);
      const Eigen::Isometry3d T = forward_kinematics(m, d, s.q)[m.frame_id(su.frame)];
      const JointVector tau = run(params_for(su), s, pose_command(T));
      CHECK(test::max_abs_diff(tau, test::gravity_from_energy(m, s.q)) < 1e-6);
      CHECK(test::max_abs_diff(tau, gravity(m, d, s.q)) < 1e-9);
    }
  }
}

TEST_CASE(
    "opspace_pd_gravity: a known pose offset and velocity give J^T (Kp e + Kd (v_d - v)) + g") {
  const Setup su{"panda/panda.urdf", "flange"};
  const Model m = test::load_model(su.file);
  Data d(m);
  auto gen = test::rng(410);
  for (int trial = 0; trial < 10; ++trial) {
    JointState s(7);
    s.q = test::random_q(m, gen, 0.1);
    s.qdot = test::random_vector(7, gen, 0.5);
    const int f = m.frame_id(su.frame);
    const Eigen::Isometry3d T = forward_kinematics(m, d, s.q)[f];
    // R_d = exp(w) R and p_d = p + dp: e = (dp; w) exactly (|w| < pi).
    const Eigen::Vector3d dp = test::random_vector(3, gen, 0.05).head<3>();
    const Eigen::Vector3d w = test::random_vector(3, gen, 0.8).head<3>();
    Eigen::Isometry3d T_d = Eigen::Isometry3d::Identity();
    T_d.translation() = T.translation() + dp;
    T_d.linear() = so3_exp(w) * T.linear();
    CartesianCommand r = pose_command(T_d);
    r.twist.linear = test::random_vector(3, gen, 0.2).head<3>();
    r.twist.angular = test::random_vector(3, gen, 0.2).head<3>();
    const JointVector tau = run(params_for(su), s, r);

    const Jacobian J = compute_frame_jacobian(m, d, s.q, f);
    Eigen::Matrix<double, 6, 1> e, v_d;
    e << dp, w;
    v_d << r.twist.linear, r.twist.angular;
    const Eigen::Matrix<double, 6, 1> v = J * s.qdot;
    const Eigen::Matrix<double, 6, 1> F =
        Eigen::Map<const Eigen::Matrix<double, 6, 1>>(kKp.data()).cwiseProduct(e) +
        Eigen::Map<const Eigen::Matrix<double, 6, 1>>(kKd.data()).cwiseProduct(v_d - v);
    const JointVector expected = J.transpose() * F + test::gravity_from_energy(m, s.q);
    CHECK(test::max_abs_diff(tau, expected) < 1e-6 * (1.0 + expected.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("opspace_pd_gravity: null-space damping changes tau without a task acceleration") {
  const Setup su{"panda/panda.urdf", "flange"};
  const Model m = test::load_model(su.file);
  Data d(m);
  auto gen = test::rng(420);
  for (int trial = 0; trial < 10; ++trial) {
    JointState s(7);
    s.q = test::random_q(m, gen, 0.1);
    s.qdot = test::random_vector(7, gen, 0.5);
    const int f = m.frame_id(su.frame);
    const CartesianCommand r = pose_command(forward_kinematics(m, d, s.q)[f]);
    const JointVector plain = run(params_for(su, 0.0), s, r);
    const JointVector damped = run(params_for(su, 3.0), s, r);
    const JointVector dtau = damped - plain;
    CHECK(dtau.norm() > 1e-3);
    // The task acceleration J qddot is unchanged: J (ABA(damped) - ABA(plain)) = 0.
    const JointVector a1 = aba(m, d, s.q, s.qdot, damped);
    const JointVector a0 = aba(m, d, s.q, s.qdot, plain);
    const Jacobian J = compute_frame_jacobian(m, d, s.q, f);
    const Eigen::Matrix<double, 6, 1> dx = J * (a1 - a0);
    CHECK(dx.cwiseAbs().maxCoeff() < 1e-9 * (1.0 + (a1 - a0).cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("opspace_pd_gravity: bad frame, task and gain sizes are configuration errors") {
  Params p = params_for({"panda/panda.urdf", "hand"});
  CHECK_THROWS_WITH_AS(test::Rig<OpspacePdGravity>{p},
                       doctest::Contains("the model 'panda' has no frame 'hand'"), ConfigError);
  p.set("frame", std::string("flange"));
  p.set("task", std::string("position"));
  CHECK_THROWS_WITH_AS(test::Rig<OpspacePdGravity>{p},
                       doctest::Contains("'kp' has 6 entries, the position task has 3"),
                       ConfigError);
}
