// Inverse kinematics: analytic 2R and RRP round trips (FK of the shipped DH
// models as the oracle), numeric IK success rate on seeded random reachable
// Panda poses, each differential-IK law, the null-space rest posture, joint
// limits, and zero allocation.
#include <doctest/doctest.h>

#include <cmath>

#include "robotics/kinematics/analytic_ik.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/inverse_kinematics.hpp"
#include "robotics/math/orientation.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"
#include "support/alloc_counter.hpp"

using ganglion::test::model_path;

namespace {

double angle_diff(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

struct Rate {
  int solved = 0;
  int first_attempt = 0;  // converged without a restart
  int total = 0;
  long iterations = 0;
  double rate() const { return total ? static_cast<double>(solved) / total : 0.0; }
};

// Targets = FK of random q within limits (so reachable), solved from `start`
// (nullptr: the model's neutral posture) or from q_true + noise.
Rate run_panda(const ganglion::IkOptions& opts, std::uint64_t count, std::uint64_t salt,
               double start_noise, bool check_limits = true) {
  const ganglion::Model m = ganglion::load_urdf_file(model_path("panda/panda.urdf"));
  ganglion::Data d(m);
  const int flange = m.frame_id("flange");
  auto gen = ganglion::test::rng(salt);
  Rate r;
  for (std::uint64_t k = 0; k < count; ++k) {
    const ganglion::JointVector q_true = ganglion::test::random_q(m, gen);
    const Eigen::Isometry3d target = ganglion::frame_forward_kinematics(m, d, q_true, flange);
    ganglion::JointVector q0 = m.neutral();
    if (start_noise > 0.0) q0 = q_true + ganglion::test::random_vector(7, gen, start_noise);
    const ganglion::IkResult res = ganglion::solve_ik(m, d, flange, target, q0, opts);
    ++r.total;
    r.iterations += res.iterations;
    if (!res.converged) continue;
    if (res.restarts == 0) ++r.first_attempt;
    // Independent check of the claimed solution with a fresh FK.
    ganglion::Data check(m);
    const Eigen::Isometry3d T = ganglion::frame_forward_kinematics(m, check, d.ik_q, flange);
    const bool pos_ok = (T.translation() - target.translation()).norm() <= opts.position_tolerance;
    const bool rot_ok = opts.task == ganglion::IkTask::kPosition ||
                        ganglion::orientation_error(target.linear(), T.linear()).norm() <=
                            opts.orientation_tolerance;
    bool limits_ok = true;
    if (check_limits) {
      limits_ok = (d.ik_q.array() >= m.position_min().array()).all() &&
                  (d.ik_q.array() <= m.position_max().array()).all();
    }
    CHECK(pos_ok);
    CHECK(rot_ok);
    CHECK(limits_ok);
    if (pos_ok && rot_ok && limits_ok) ++r.solved;
  }
  return r;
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

TEST_CASE("analytic RRP IK (seed 004 sec. 1.3) round trip through the DH model") {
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

TEST_CASE(
    "numeric IK (DLS): success rate on random reachable Panda poses from the neutral posture") {
  const ganglion::IkOptions opts;  // DLS, pose, 1e-6 m / 1e-6 rad, limits respected
  const auto n = ganglion::test::count_or(1000);
  const Rate r = run_panda(opts, n, 120, 0.0);
  MESSAGE("Panda DLS IK: ", r.solved, "/", r.total, " solved (", 100.0 * r.rate(),
          "%), mean iterations ", static_cast<double>(r.iterations) / r.total,
          " (all attempts, restarts included), ", r.first_attempt,
          " without a restart; tolerance 1e-6 m / 1e-6 rad");
  CHECK(r.rate() >= 0.995);
}

TEST_CASE(
    "numeric IK: pseudo-inverse and DLS from nearby starts, Jacobian transpose position-only") {
  ganglion::IkOptions pinv;
  pinv.method = ganglion::IkMethod::kPseudoInverse;
  const Rate rp = run_panda(pinv, 200, 121, 0.2);
  MESSAGE("pseudo-inverse: ", 100.0 * rp.rate(), "%, mean iterations ",
          static_cast<double>(rp.iterations) / rp.total);
  CHECK(rp.rate() >= 0.98);

  ganglion::IkOptions jt;
  jt.method = ganglion::IkMethod::kJacobianTranspose;
  jt.task = ganglion::IkTask::kPosition;
  jt.max_iterations = 2000;
  jt.max_restarts = 2;
  jt.position_tolerance = 1e-5;
  const Rate rt = run_panda(jt, 100, 122, 0.2);
  MESSAGE("Jacobian transpose (position, 1e-5 m): ", 100.0 * rt.rate(), "%, mean iterations ",
          static_cast<double>(rt.iterations) / rt.total);
  CHECK(rt.rate() >= 0.9);
}

TEST_CASE("null-space rest posture: same task accuracy, closer to the rest posture") {
  const ganglion::Model m = ganglion::load_urdf_file(model_path("panda/panda.urdf"));
  ganglion::Data d(m);
  const int flange = m.frame_id("flange");
  auto gen = ganglion::test::rng(130);
  ganglion::IkOptions plain;
  plain.task = ganglion::IkTask::kPosition;
  plain.max_restarts = 0;
  plain.max_iterations = 300;
  ganglion::IkOptions rest = plain;
  rest.nullspace_gain = 0.2;
  rest.rest = m.neutral();
  int closer = 0, both = 0;
  for (int k = 0; k < 100; ++k) {
    const ganglion::JointVector q_true = ganglion::test::random_q(m, gen, 0.3);
    const Eigen::Isometry3d target = ganglion::frame_forward_kinematics(m, d, q_true, flange);
    const ganglion::JointVector q0 = q_true + ganglion::test::random_vector(7, gen, 0.3);
    const auto a = ganglion::solve_ik(m, d, flange, target, q0, plain);
    const double dist_plain = (d.ik_q - rest.rest).norm();
    const auto b = ganglion::solve_ik(m, d, flange, target, q0, rest);
    const double dist_rest = (d.ik_q - rest.rest).norm();
    if (a.converged && b.converged) {
      ++both;
      if (dist_rest < dist_plain) ++closer;
    }
  }
  MESSAGE("null space: ", closer, "/", both, " solutions closer to rest with the secondary task");
  CHECK(both >= 90);
  CHECK(closer >= 0.9 * both);
}

TEST_CASE("IK step and iterative IK allocate nothing") {
  if (!ganglion::test::allocation_counting_available()) return;
  const ganglion::Model m = ganglion::load_urdf_file(model_path("panda/panda.urdf"));
  ganglion::Data d(m);
  const int flange = m.frame_id("flange");
  const ganglion::JointVector q_true =
      ganglion::JointVector::Constant(7, 0.3) - 0.5 * ganglion::JointVector::Unit(7, 3);
  const Eigen::Isometry3d target = ganglion::frame_forward_kinematics(m, d, q_true, flange);
  ganglion::IkOptions opts;
  opts.nullspace_gain = 0.1;
  opts.rest = m.neutral();
  const ganglion::JointVector q0 = m.neutral();
  ganglion::test::AllocationGuard guard;
  ganglion::ik_step(m, d, q0, flange, target, opts);
  const auto res = ganglion::solve_ik(m, d, flange, target, q0, opts);
  CHECK(guard.count() == 0);
  CHECK(res.converged);
}
