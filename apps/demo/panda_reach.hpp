#pragma once
/// @file panda_reach.hpp
/// The main demo: configs/panda/reach.yaml — the Panda in MuJoCo reaching a
/// Cartesian goal under operational-space inverse dynamics with a null-space
/// posture — run deterministically, recorded to CSV, plotted, summarised.
/// A library so that the closed-loop tests check the very run the demo shows.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "robotics/types/joint_vector.hpp"

namespace ganglion::demo {

/// What to run.
struct PandaReachOptions {
  std::string config;                  ///< graph file; default: configs/panda/reach.yaml
  double duration_s = 8.0;             ///< simulated seconds
  std::vector<std::string> overrides;  ///< "component.param=value", as --set
  std::filesystem::path output_dir;    ///< where the CSV (and plots) go; empty: no recording
  bool plot = true;                    ///< draw the PNGs with `ganglion plot`'s code
};

/// What the run did. Errors are against the planner's last reference (its goal).
struct PandaReachResult {
  double position_error_m = 0;         ///< |p_goal - p| at the end, m
  double orientation_error_rad = 0;    ///< rotation angle of R_goal R^T at the end, rad
  double max_tracking_error_m = 0;     ///< max |p_ref - p| over the run, m
  double max_hold_drift_m = 0;         ///< max |p_goal - p| after the path ended, m
  double peak_effort = 0;              ///< max |tau_i| sent to the robot, N*m
  int peak_joint = 0;                  ///< its joint (0-based)
  double peak_effort_ratio = 0;        ///< max |tau_i| / limit_i over joints and time
  std::int64_t actuator_status = -1;   ///< last actuators.limits status (3: tripped)
  bool faulted = false;                ///< a component faulted (the run stopped)
  std::string fault;                   ///< its reason
  JointVector final_q;                 ///< joint positions at the end, rad
  double simulated_s = 0, wall_s = 0;  ///< simulated and wall-clock time of the run
  std::filesystem::path csv;           ///< the recording, if any
  std::vector<std::filesystem::path> figures;  ///< PNGs, if plotted
};

/// The shipped config.
std::string default_reach_config();

/// Loads, runs and measures the reach. Throws ConfigError on a bad config.
PandaReachResult run_panda_reach(const PandaReachOptions& options);

}  // namespace ganglion::demo
