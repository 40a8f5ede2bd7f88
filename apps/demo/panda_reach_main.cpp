// ganglion-demo: the Panda in MuJoCo reaches a Cartesian goal under
// operational-space inverse dynamics with a dynamically consistent
// null-space posture (Khatib 1987), in deterministic mode. Prints the final
// errors, the peak effort and the speed, and writes the CSV and the plots
// into an output folder (default out/panda-reach).
//   ganglion-demo [--output DIR] [--duration S] [--set component.param=value]...
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

#include "demo/panda_reach.hpp"

int main(int argc, char** argv) {
  using namespace ganglion;
  demo::PandaReachOptions o;
  o.output_dir = "out/panda-reach";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--output" || a == "--duration" || a == "--set") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--output") o.output_dir = v;
      if (a == "--duration") o.duration_s = std::stod(v);
      if (a == "--set") o.overrides.push_back(v);
    } else {
      std::fprintf(stderr,
                   "usage: ganglion-demo [--output DIR] [--duration S] "
                   "[--set component.param=value]...\n");
      return 2;
    }
  }
  std::printf(
      "ganglion demo: the Panda reaches a Cartesian goal in MuJoCo\n"
      "  graph %s: mujoco.robot -> kinematics.fk -> planners.cartesian_path ->\n"
      "  controllers.opspace_inverse_dynamics (null-space posture) -> actuators.limits,\n"
      "  1 kHz, deterministic executor\n\n",
      demo::default_reach_config().c_str());
  demo::PandaReachResult r;
  try {
    r = demo::run_panda_reach(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ganglion-demo: %s\n", e.what());
    return 1;
  }
  std::printf("  final position error     %.3g m\n", r.position_error_m);
  std::printf("  final orientation error  %.3g rad\n", r.orientation_error_rad);
  std::printf("  max tracking error       %.3g m (hand against the planner's path)\n",
              r.max_tracking_error_m);
  std::printf(
      "  max drift while holding  %.3g m (after the path; the posture task moves the arm)\n",
      r.max_hold_drift_m);
  std::printf("  peak effort              %.3g N*m (joint %d; %.0f%% of a joint's limit at most)\n",
              r.peak_effort, r.peak_joint + 1, 100.0 * r.peak_effort_ratio);
  std::printf("  simulated                %.2f s in %.3f s wall (%.1fx real time)\n", r.simulated_s,
              r.wall_s, r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0);
  if (!r.csv.empty()) {
    std::printf("  wrote %s\n", std::filesystem::proximate(r.csv).string().c_str());
    if (!r.figures.empty()) {
      std::printf("        %s/",
                  std::filesystem::proximate(r.figures.front().parent_path()).c_str());
      for (const auto& f : r.figures) std::printf(" %s", f.filename().c_str());
      std::printf("\n");
    }
  }
  if (r.faulted) {
    std::fprintf(stderr, "ganglion-demo: the run stopped: %s\n", r.fault.c_str());
    return 1;
  }
  const bool ok =
      r.position_error_m < 1e-3 && r.orientation_error_rad < 1e-3 && r.actuator_status != 3;
  std::printf("\n%s\n", ok ? "goal reached within 1 mm / 1 mrad" : "GOAL NOT REACHED");
  return ok ? 0 : 1;
}
