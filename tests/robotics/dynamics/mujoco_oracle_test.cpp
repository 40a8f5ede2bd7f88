// RNEA, the bias h = C qdot + g and the CRBA mass matrix against MuJoCo 2.2
// (mj_rne, qfrc_bias, mj_fullM) on configs/models/<robot>/<robot>.xml, MJCF
// files written to match the URDFs (armature, damping, frictionloss 0, same
// gravity), for the Panda and the RRP robot on >= 1000 seeded states, to 1e-9.
// Also ABA against MuJoCo's forward dynamics (qacc, no constraints active).
#include <doctest/doctest.h>

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "dynamics_test_util.hpp"
#include "robotics/dynamics/aba.hpp"
#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/rnea.hpp"

using ganglion::JointVector;
using ganglion::test::max_abs_diff;

namespace {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

void compare_with_mujoco(const std::string& robot, std::uint64_t salt) {
  CAPTURE(robot);
  const ganglion::Model m = ganglion::test::load_dynamics_model(robot + "/" + robot + ".urdf");
  ganglion::Data d(m);
  char error[1000] = "";
  const std::string xml = ganglion::test::model_path(robot + "/" + robot + ".xml");
  std::unique_ptr<mjModel, MjModelDeleter> mm(
      mj_loadXML(xml.c_str(), nullptr, error, sizeof error));
  INFO("MuJoCo: " << error);
  REQUIRE(mm != nullptr);
  REQUIRE(mm->nv == m.nq());
  REQUIRE(mm->nq == m.nq());
  mm->opt.disableflags |= mjDSBL_CONSTRAINT;  // joint limits must not act on qacc
  std::unique_ptr<mjData, MjDataDeleter> md(mj_makeData(mm.get()));
  const int n = m.nq();
  auto gen = ganglion::test::rng(salt);
  const auto count = ganglion::test::count_or(1000);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M_mj(n, n);
  Eigen::VectorXd tau_mj(n);
  double worst_tau = 0.0, worst_h = 0.0, worst_M = 0.0, worst_qdd = 0.0;
  for (std::uint64_t k = 0; k < count; ++k) {
    const JointVector q = ganglion::test::random_q(m, gen);
    const JointVector qd = ganglion::test::random_vector(n, gen, 2.0);
    const JointVector qdd = ganglion::test::random_vector(n, gen, 10.0);
    for (int i = 0; i < n; ++i) {
      md->qpos[i] = q[i];
      md->qvel[i] = qd[i];
    }
    mj_fwdPosition(mm.get(), md.get());
    mj_fwdVelocity(mm.get(), md.get());
    mj_fullM(mm.get(), M_mj.data(), md->qM);
    const Eigen::Map<const Eigen::VectorXd> bias(md->qfrc_bias, n);
    for (int i = 0; i < n; ++i) md->qacc[i] = qdd[i];
    mj_rne(mm.get(), md.get(), 1, tau_mj.data());

    worst_M = std::max(worst_M, max_abs_diff(ganglion::crba(m, d, q), M_mj));
    worst_h = std::max(worst_h, max_abs_diff(ganglion::nonlinear_effects(m, d, q, qd), bias));
    worst_tau = std::max(worst_tau, max_abs_diff(ganglion::rnea(m, d, q, qd, qdd), tau_mj));

    // Forward dynamics: MuJoCo's qacc under qfrc_applied = tau.
    JointVector tau(n);
    for (int i = 0; i < n; ++i) md->qfrc_applied[i] = tau[i] = tau_mj[i];
    mj_forward(mm.get(), md.get());
    const Eigen::Map<const Eigen::VectorXd> qacc(md->qacc, n);
    worst_qdd = std::max(worst_qdd, max_abs_diff(ganglion::aba(m, d, q, qd, tau), qacc));
    for (int i = 0; i < n; ++i) md->qfrc_applied[i] = 0.0;
  }
  MESSAGE(robot << " vs MuJoCo over " << count << " states: |M| " << worst_M << ", |h| " << worst_h
                << ", |tau| " << worst_tau << ", |qddot| " << worst_qdd);
  CHECK(worst_M < 1e-9);
  CHECK(worst_h < 1e-9);
  CHECK(worst_tau < 1e-9);
  CHECK(worst_qdd < 1e-9);
}

}  // namespace

TEST_CASE("Panda: RNEA, bias and mass matrix equal MuJoCo's to 1e-9") {
  compare_with_mujoco("panda", 900);
}

TEST_CASE("RRP robot: RNEA, bias and mass matrix equal MuJoCo's to 1e-9") {
  compare_with_mujoco("rrp", 910);
}
