#pragma once
/// @file plot.hpp
/// `ganglion plot RUN.csv`: PNG figures of a recording, drawn by gnuplot.
///
/// Both recordings plot: the `record:` section's CSV (header
/// `t,<component>.<port>.seq,<component>.<port>.<field>[i],...`, any number
/// of ports) and `ganglion run --record component.port=FILE.csv`'s (header
/// `t,seq,<field>[i],...`, one port, named after the file in the legends).
/// Columns are grouped by what they are, from their field names:
///   joints.png   q[i] of every port, one panel per joint: measured states
///                (ports with qdot but no qddot: JointState) solid, references
///                (ports with qddot: JointCommand) dashed
///   errors.png   reference minus measured q[i], per joint, when both exist
///   velocities.png qdot[i] of the same ports
///   efforts.png  tau[i] of every JointEffort port, per joint
///   task.png     position[0..2] of every Pose / CartesianCommand port (x, y, z
///                panels) and, if present, the orientation quaternion
/// A figure whose columns are absent is not drawn.

#include <filesystem>
#include <string>
#include <vector>

namespace ganglion::cli {

/// What `plot` produced.
struct PlotResult {
  std::vector<std::filesystem::path> figures;  ///< PNGs written
  std::string script;                          ///< the gnuplot script that drew them
};

/// Draws the figures of `csv` into `out_dir` (created if missing). Throws
/// std::runtime_error naming the file for an unreadable or empty CSV, and
/// when gnuplot is missing or fails (with its exit status).
PlotResult plot_csv(const std::filesystem::path& csv, const std::filesystem::path& out_dir);

}  // namespace ganglion::cli
