// Numeric inverse kinematics: success rate on seeded random reachable Panda
// poses (checked by an independent FK), each differential-IK law, the
// null-space rest posture, joint limits, and zero allocation.
#include <doctest/doctest.h>

#include <cmath>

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
