// Framework overhead in simulation: the Panda's operational-space reach
// (configs/panda/reach.yaml, without its recording) as a ganglion graph in the
// deterministic executor, against a raw loop in this binary that steps the same
// MuJoCo scene with the same law written out by hand: forward kinematics and
// the frame Jacobian (what kinematics.fk publishes), the quintic Cartesian
// path from the measured start pose, operational-space inverse dynamics with
// the null-space posture, and the effort clamp. One iteration is one whole
// 4 s reach (4000 ticks at 1 kHz) from the ready pose. ganglion/raw time is
// the overhead: the goal is <= 1.11 (simulated seconds per wall second of the
// graph >= 0.9 of the raw loop's).
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/ratio_reporter.hpp"
#include "robotics/dynamics/operational_space.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/math/orientation.hpp"
#include "robotics/model/model_file.hpp"
#include "robotics/trajectory/cartesian_path.hpp"
#include "robotics/trajectory/quintic_polynomial.hpp"
#include "runtime/deterministic_executor.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"

namespace {

using namespace ganglion;

const std::string kConfigs = GANGLION_CONFIG_DIR;
constexpr std::int64_t kTicks = 4000;    // 4 s at 1 kHz
constexpr double kDt = 1e-3;             // s
constexpr double kPathEnd = 3.0;         // s, the config's planner time

void count_simulated_seconds(benchmark::State& state) {
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(kTicks) * kDt * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void reach_graph(benchmark::State& state) {
  bench::pin_this_thread(1);
  GraphSpec spec = load_graph_spec(kConfigs + "/panda/reach.yaml");
  spec.sections.clear();  // no recording: the raw loop records nothing either
  PluginRegistry registry;
  const auto graph = build_graph(spec, registry);
  for (auto _ : state) {
    DeterministicExecutor exec(*graph);
    exec.start();
    const RunStatus s = exec.run_for(kTicks * 1'000'000);
    exec.stop();
    if (s.faulted) state.SkipWithError(s.fault.c_str());
  }
  count_simulated_seconds(state);
}

// The same reach, by hand.
void reach_raw_mujoco(benchmark::State& state) {
  bench::pin_this_thread(1);
  char error[1000] = "";
  const std::string scene = kConfigs + "/models/panda/panda_scene.xml";
  mjModel* m = mj_loadXML(scene.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) throw std::runtime_error(scene + ": " + error);
  mjData* d = mj_makeData(m);
  const int key = mj_name2id(m, mjOBJ_KEY, "ready");
  const Model model = load_model_file(kConfigs + "/models/panda/panda.urdf");
  Data data(model);
  OperationalSpace os;
  const int frame = model.frame_id("flange");
  const int n = model.nq();

  Pose goal;
  goal.position = Eigen::Vector3d(0.45, 0.20, 0.45);
  goal.orientation = Eigen::Quaterniond(-0.103409711, 0.9738329945, -0.1900144988,
                                        -0.06964352679).normalized();
  JointVector posture(n);
  posture << 0, -0.785398163, 0, -2.35619449, 0, 1.570796327, 0.785398163;
  const double kp = 100, kd = 20, kp_n = 25, kd_n = 10;
  JointVector limit(n);
  for (int i = 0; i < n; ++i) limit[i] = model.joints[static_cast<std::size_t>(i)].limits.effort;
  const QuinticPolynomial s_of_t(0.0, kPathEnd, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0});

  JointVector q(n), qd(n), tau0(n), tau(n);
  Eigen::Matrix<double, 6, 1> e, a, v_d, a_d, F;
  for (auto _ : state) {
    mj_resetDataKeyframe(m, d, key);
    mj_forward(m, d);
    CartesianPath path(goal, goal);
    for (std::int64_t k = 0; k < kTicks; ++k) {
      for (int i = 0; i < n; ++i) {
        q[i] = d->qpos[i];
        qd[i] = d->qvel[i];
      }
      // kinematics.fk: pose and twist of the flange.
      const Eigen::Isometry3d T = frame_forward_kinematics(model, data, q, frame);
      const Jacobian& Jf = frame_jacobian(model, data, frame, ReferenceFrame::kWorldAligned);
      const Eigen::Matrix<double, 6, 1> twist = Jf * qd;
      benchmark::DoNotOptimize(twist);
      // planners.cartesian_path: from the first measured pose to the goal.
      if (k == 0) {
        Pose start;
        start.position = T.translation();
        start.orientation = Eigen::Quaterniond(T.linear()).normalized();
        path = CartesianPath(start, goal);
      }
      const CartesianState ref =
          path.at(s_of_t.sample(std::min(static_cast<double>(k) * kDt, kPathEnd)));
      // controllers.opspace_inverse_dynamics.
      operational_space(model, data, q, qd, frame, TaskSpace::kPose, os);
      const Eigen::Isometry3d& pose = data.frame_pose[static_cast<std::size_t>(frame)];
      e.head<3>() = ref.pose.position - pose.translation();
      e.tail<3>() = orientation_error(ref.pose.orientation.toRotationMatrix(), pose.linear());
      v_d << ref.velocity.linear, ref.velocity.angular;
      a_d << ref.linear_acceleration, ref.angular_acceleration;
      a = a_d + kd * (v_d - os.J * qd) + kp * e;
      F = os.Lambda * a + os.eta;
      tau0 = data.M * (kp_n * (posture - q) - kd_n * qd) + data.tau;
      tau.noalias() = os.J.transpose() * F;
      tau.noalias() += os.P * tau0;
      // actuators.limits: the clamp and the finiteness check.
      tau = tau.cwiseMax(-limit).cwiseMin(limit);
      if (!tau.allFinite()) state.SkipWithError("effort not finite");
      for (int i = 0; i < n; ++i) d->qfrc_applied[i] = tau[i];
      mj_step(m, d);
    }
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  count_simulated_seconds(state);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace

BENCHMARK(reach_graph)->Name("panda_reach_4s:ganglion")->Unit(benchmark::kMillisecond);
BENCHMARK(reach_raw_mujoco)->Name("panda_reach_4s:raw_mujoco")->Unit(benchmark::kMillisecond);
