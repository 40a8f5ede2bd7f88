#include "demo/panda_reach.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "ganglion/plot.hpp"
#include "robotics/math/orientation.hpp"
#include "robotics/model/model_file.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "robotics/types/spatial.hpp"
#include "runtime/errors.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"
#include "runtime/run.hpp"

namespace ganglion::demo {

namespace fs = std::filesystem;

std::string default_reach_config() {
  return std::string(GANGLION_CONFIG_DIR) + "/panda/reach.yaml";
}

namespace {

// Latest and extreme values of the taps the summary reads, drained between slices.
struct Watch {
  std::shared_ptr<QueueChannel<Pose>> pose;
  std::shared_ptr<QueueChannel<CartesianCommand>> reference;
  std::shared_ptr<QueueChannel<JointEffort>> effort;
  std::shared_ptr<QueueChannel<JointState>> state;
  std::shared_ptr<QueueChannel<std::int64_t>> status;

  Pose last_pose;
  CartesianCommand last_reference;
  bool have_pose = false, have_reference = false;
  JointVector q;
  JointVector limits;
  double path_end_s = 0;

  void drain(PandaReachResult& r) {
    // Reference and pose are written in the same tick: pair them by stamp.
    Sample<CartesianCommand> ref;
    Sample<Pose> p;
    while (pose->pop(p)) {
      while (reference->pop(ref)) {
        last_reference = ref.value;
        have_reference = true;
        if (ref.stamp_ns >= p.stamp_ns) break;
      }
      last_pose = p.value;
      have_pose = true;
      if (!have_reference) continue;
      const double e = (last_reference.pose.position - p.value.position).norm();
      r.max_tracking_error_m = std::max(r.max_tracking_error_m, e);
      if (p.stamp_ns * 1e-9 > path_end_s) r.max_hold_drift_m = std::max(r.max_hold_drift_m, e);
    }
    Sample<JointEffort> tau;
    while (effort->pop(tau)) {
      for (int i = 0; i < tau.value.size(); ++i) {
        const double a = std::abs(tau.value.tau[i]);
        if (a > r.peak_effort) {
          r.peak_effort = a;
          r.peak_joint = i;
        }
        if (i < limits.size() && limits[i] > 0) {
          r.peak_effort_ratio = std::max(r.peak_effort_ratio, a / limits[i]);
        }
      }
    }
    Sample<JointState> s;
    while (state->pop(s)) q = s.value.q;
    Sample<std::int64_t> st;
    while (status->pop(st)) r.actuator_status = st.value;
  }
};

}  // namespace

PandaReachResult run_panda_reach(const PandaReachOptions& options) {
  const std::string config = options.config.empty() ? default_reach_config() : options.config;
  GraphSpec spec = load_graph_spec(config, options.overrides);

  // The recording goes to the output folder, or nowhere.
  PandaReachResult r;
  for (auto it = spec.sections.begin(); it != spec.sections.end();) {
    if (it->name != "record") {
      ++it;
      continue;
    }
    if (options.output_dir.empty()) {
      it = spec.sections.erase(it);
      continue;
    }
    YAML::Node node = YAML::Clone(*it->node);
    r.csv = options.output_dir / fs::path(node["file"].as<std::string>()).filename();
    node["file"] = r.csv.string();
    it->node = std::make_shared<const YAML::Node>(node);
    ++it;
  }

  PluginRegistry registry;
  const auto graph = build_unfinalized_graph(spec, registry);
  Watch w;
  constexpr std::size_t kCapacity = 1024;  // > one 0.25 s slice at 1 kHz
  w.pose = graph->tap<Pose>("fk.pose", kCapacity);
  w.reference = graph->tap<CartesianCommand>("planner.reference", kCapacity);
  w.effort = graph->tap<JointEffort>("limits.effort", kCapacity);
  w.state = graph->tap<JointState>("robot.state", kCapacity);
  w.status = graph->tap<std::int64_t>("limits.status", kCapacity);
  graph->finalize();

  // Effort limits and the end of the path, from the config's own parameters.
  for (const ComponentSpec& c : spec.components) {
    if (c.name == "controller" && c.params.count("model")) {
      ParamSpec path;
      path.name = "model";
      path.type = ParamType::kPath;
      const Model model = load_model_file(
          std::get<std::string>(convert_param(c.params.at("model"), path, c.name)));
      w.limits.resize(model.nq());
      for (int i = 0; i < model.nq(); ++i) {
        w.limits[i] = model.joints[static_cast<std::size_t>(i)].limits.effort;
      }
    }
    if (c.name == "planner" && c.params.count("times")) {
      const RawParam& times = c.params.at("times");
      for (const auto& t : times.is_list ? times.list : std::vector<std::string>{times.scalar}) {
        w.path_end_s = std::max(w.path_end_s, std::stod(t));
      }
    }
  }

  const auto total = static_cast<std::int64_t>(std::llround(options.duration_s * 1e9));
  const DeterministicRun run =
      run_deterministic(*graph, total, [&](const DeterministicExecutor&) { w.drain(r); });
  w.drain(r);
  r.faulted = run.status.faulted;
  r.fault = run.status.fault;
  r.simulated_s = run.simulated_ns * 1e-9;
  r.wall_s = run.wall_seconds;
  r.final_q = w.q;
  if (w.have_pose && w.have_reference) {
    r.position_error_m = (w.last_reference.pose.position - w.last_pose.position).norm();
    r.orientation_error_rad =
        w.last_reference.pose.orientation.angularDistance(w.last_pose.orientation);
  }
  if (options.plot && !r.csv.empty()) {
    r.figures = cli::plot_csv(r.csv, options.output_dir / "reach_plots").figures;
  }
  return r;
}

}  // namespace ganglion::demo
