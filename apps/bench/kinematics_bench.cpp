// ganglion kinematics vs Orocos KDL on the same Panda (KDL's chain built from
// the published DH table, ours loaded from configs/models/panda/panda.urdf)
// and the same 1024 seeded random configurations, cycled in the same order.
//   FK to the flange, all-frame FK, flange Jacobian (FK included on both
//   sides), Jdot*qdot, one damped-least-squares IK step (FK + Jacobian +
//   damped solve on both sides).
// Run pinned to one CPU; the ratio reporter prints ganglion/KDL medians.
#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>
#include <vector>

#include "bench/ratio_reporter.hpp"
#include "kdl_panda.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/inverse_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/kinematics/jacobian_derivative.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/urdf_loader.hpp"

namespace {

constexpr std::size_t kConfigs = 1024;

// Everything both implementations need, built once.
struct Fixture {
  ganglion::Model model = ganglion::load_urdf_file(GANGLION_MODELS_DIR "/panda/panda.urdf");
  int flange = model.frame_id("flange");
  KDL::Chain chain = ganglion::test::kdl_panda_chain();
  std::vector<ganglion::JointVector> q, qdot;
  std::vector<KDL::JntArray> kq, kqdot;
  std::vector<Eigen::Isometry3d> target;  // flange poses near each q: the IK step's goal
  std::vector<KDL::Frame> ktarget;

  Fixture() {
    std::mt19937_64 gen(20261214);
    ganglion::Data d(model);
    for (std::size_t k = 0; k < kConfigs; ++k) {
      ganglion::JointVector qi(7), vi(7), qt(7);
      for (int i = 0; i < 7; ++i) {
        const auto& l = model.joints[static_cast<std::size_t>(i)].limits;
        qi[i] = std::uniform_real_distribution<double>(l.position_min, l.position_max)(gen);
        vi[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(gen);
        qt[i] = qi[i] + std::uniform_real_distribution<double>(-0.1, 0.1)(gen);
      }
      q.push_back(qi);
      qdot.push_back(vi);
      kq.push_back(ganglion::test::to_kdl(qi));
      kqdot.push_back(ganglion::test::to_kdl(vi));
      const Eigen::Isometry3d T = ganglion::frame_forward_kinematics(model, d, qt, flange);
      target.push_back(T);
      KDL::Frame f;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) f.M(r, c) = T(r, c);
        f.p(r) = T(r, 3);
      }
      ktarget.push_back(f);
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

const bool pinned = ganglion::bench::pin_this_thread(1);

void fk_flange_ganglion(benchmark::State& state) {
  const Fixture& f = fixture();
  ganglion::Data d(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ganglion::frame_forward_kinematics(f.model, d, f.q[k], f.flange));
    k = (k + 1) % kConfigs;
  }
}

void fk_flange_kdl(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainFkSolverPos_recursive fk(f.chain);
  KDL::Frame out;
  std::size_t k = 0;
  for (auto _ : state) {
    fk.JntToCart(f.kq[k], out);
    benchmark::DoNotOptimize(out);
    k = (k + 1) % kConfigs;
  }
}

void fk_all_frames_ganglion(benchmark::State& state) {
  const Fixture& f = fixture();
  ganglion::Data d(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ganglion::forward_kinematics(f.model, d, f.q[k]).data());
    k = (k + 1) % kConfigs;
  }
}

void fk_all_frames_kdl(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainFkSolverPos_recursive fk(f.chain);
  std::vector<KDL::Frame> out(f.chain.getNrOfSegments());
  std::size_t k = 0;
  for (auto _ : state) {
    fk.JntToCart(f.kq[k], out);
    benchmark::DoNotOptimize(out.data());
    k = (k + 1) % kConfigs;
  }
}

void jacobian_ganglion(benchmark::State& state) {
  const Fixture& f = fixture();
  ganglion::Data d(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ganglion::compute_frame_jacobian(f.model, d, f.q[k], f.flange).data());
    k = (k + 1) % kConfigs;
  }
}

void jacobian_kdl(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainJntToJacSolver solver(f.chain);
  KDL::Jacobian J(7);
  std::size_t k = 0;
  for (auto _ : state) {
    solver.JntToJac(f.kq[k], J);
    benchmark::DoNotOptimize(J.data.data());
    k = (k + 1) % kConfigs;
  }
}

void jdot_qdot_ganglion(benchmark::State& state) {
  const Fixture& f = fixture();
  ganglion::Data d(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        ganglion::frame_jdot_qdot(f.model, d, f.q[k], f.qdot[k], f.flange).data());
    k = (k + 1) % kConfigs;
  }
}

void jdot_qdot_kdl(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainJntToJacDotSolver solver(f.chain);
  solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);
  KDL::JntArrayVel qv(7);
  KDL::Twist out;
  std::size_t k = 0;
  for (auto _ : state) {
    qv.q = f.kq[k];
    qv.qdot = f.kqdot[k];
    solver.JntToJacDot(qv, out);
    benchmark::DoNotOptimize(out);
    k = (k + 1) % kConfigs;
  }
}

void dls_ik_step_ganglion(benchmark::State& state) {
  const Fixture& f = fixture();
  ganglion::Data d(f.model);
  ganglion::IkOptions opts;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        ganglion::ik_step(f.model, d, f.q[k], f.flange, f.target[k], opts).data());
    k = (k + 1) % kConfigs;
  }
}

// KDL's nearest equivalent: FK, the pose error as a twist (KDL::diff), and the
// weighted damped least-squares velocity solver (SVD based) with lambda = 0.05.
void dls_ik_step_kdl(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainFkSolverPos_recursive fk(f.chain);
  KDL::ChainIkSolverVel_wdls ik(f.chain);
  ik.setLambda(0.05);
  KDL::Frame pose;
  KDL::JntArray dq(7);
  std::size_t k = 0;
  for (auto _ : state) {
    fk.JntToCart(f.kq[k], pose);
    const KDL::Twist err = KDL::diff(pose, f.ktarget[k]);
    ik.CartToJnt(f.kq[k], err, dq);
    benchmark::DoNotOptimize(dq.data.data());
    k = (k + 1) % kConfigs;
  }
}

}  // namespace

BENCHMARK(fk_flange_ganglion)->Name("fk_flange:ganglion");
BENCHMARK(fk_flange_kdl)->Name("fk_flange:kdl");
BENCHMARK(fk_all_frames_ganglion)->Name("fk_all_frames:ganglion");
BENCHMARK(fk_all_frames_kdl)->Name("fk_all_frames:kdl");
BENCHMARK(jacobian_ganglion)->Name("jacobian:ganglion");
BENCHMARK(jacobian_kdl)->Name("jacobian:kdl");
BENCHMARK(jdot_qdot_ganglion)->Name("jdot_qdot:ganglion");
BENCHMARK(jdot_qdot_kdl)->Name("jdot_qdot:kdl");
BENCHMARK(dls_ik_step_ganglion)->Name("dls_ik_step:ganglion");
BENCHMARK(dls_ik_step_kdl)->Name("dls_ik_step:kdl");
