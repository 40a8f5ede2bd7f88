#pragma once
/// @file cartesian_path.hpp
/// planners.cartesian_path: an SE(3) path through Cartesian waypoints
/// (straight lines and shortest-arc slerps), time-scaled by a 1-D profile.

#include <vector>

#include "robotics/trajectory/cartesian_path.hpp"
#include "robotics/trajectory/lspb.hpp"
#include "robotics/trajectory/quintic_polynomial.hpp"
#include "robotics/types/spatial.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// A task-space reference for one frame through m waypoints, in the base
/// frame. Waypoint k is the position row k of `positions` (rows of 3: x, y,
/// z, m) and the orientation row k of `orientations` (rows of 4: a
/// quaternion w, x, y, z; normalised here, its norm must be within 1e-3 of
/// 1). Between consecutive poses the path is a straight line in position and
/// a slerp about a fixed axis in orientation (CartesianPath), and
/// the path parameter s runs from 0 to 1 with a rest-to-rest profile, so the
/// reference is at rest at every waypoint.
///
/// Start. If the `pose` input is not connected, the path starts at waypoint
/// 0 (m >= 2). If it is connected, the path starts at the first measured
/// pose it receives (latched once per activation) and then visits every
/// waypoint (m >= 1): "reach this goal from wherever the arm is". Until that
/// pose arrives nothing is published.
///
/// Time. The trajectory clock is t = tick time - `start_time`; the start pose
/// is held for t < 0. Profiles:
///  - "quintic": quintic s(t) (zero velocity and acceleration at both ends)
///    on each segment; `times` gives the arrival time at each waypoint (m
///    entries, strictly increasing, >= 0). Without the input, segment k goes
///    from waypoint k at times[k] to k + 1 at times[k + 1] (waypoint 0 is
///    held until times[0]); with it, the first segment goes from the measured
///    pose at max(0, t_latch) to waypoint 0 at times[0] (a pose latched at or
///    after times[0] is a fault).
///  - "trapezoid": minimum-time trapezoid on s under the linear and angular
///    velocity and acceleration limits (s bounded by v / L and omega / theta,
///    L the segment's length and theta its rotation angle; the tighter binds).
///  - "jerk_limited": the time-optimal jerk-limited motion on s under the
///    six limits (JerkLimitedCartesianMotion).
/// The limit profiles take no `times`: segments follow each other directly
/// from t = 0 (or from the latch). After the last waypoint it is held with
/// zero velocity and acceleration.
class CartesianPathPlanner final : public Component {
 public:
  static constexpr const char* kType = "planners.cartesian_path";
  static constexpr const char* kDoc =
      "Cartesian SE(3) path through waypoints (line + slerp), quintic, trapezoid or "
      "jerk_limited time scaling; optionally from the measured pose";
  static std::vector<ParamSpec> param_specs();

  Input<Pose> pose{this,
                   "pose",
                   "measured pose of the frame (base frame); if connected, the path starts at "
                   "the first one received",
                   {.required = false}};
  Output<CartesianCommand> reference{this, "reference",
                                     "desired pose, twist and accelerations (base frame)"};

  /// True once the path is planned (at activation without the input, at the
  /// first measured pose with it).
  bool planned() const { return planned_; }
  /// Arrival time of the last waypoint on the trajectory clock, s (after planning).
  double duration() const { return segments_.empty() ? 0.0 : segments_[used_ - 1].t1; }
  /// Number of segments planned.
  int segments() const { return static_cast<int>(used_); }
  /// Start and end time of segment k on the trajectory clock, s.
  double segment_start(int k) const { return segments_[static_cast<std::size_t>(k)].t0; }
  double segment_end(int k) const { return segments_[static_cast<std::size_t>(k)].t1; }
  /// Writes the reference at trajectory time t (s since start_time); the path
  /// must be planned. Never allocates.
  void sample(double t, CartesianCommand& out) const noexcept;

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  enum class Profile { kQuintic, kTrapezoid, kJerkLimited };
  struct Segment {
    CartesianPath path{Pose{}, Pose{}};
    double t0 = 0.0, t1 = 0.0;  // s, trajectory clock
    QuinticPolynomial quintic{0.0, 1.0, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    Lspb trapezoid{0.0, 1.0, 0.0, 0.0, 0.0};
    JerkLimitedCartesianMotion jerk;
  };

  /// Plans segment `index` from `from` to `to`, starting at t0 (quintic: ending
  /// at t1). Returns false on a planning failure (jerk-limited generator).
  bool plan_segment(std::size_t index, const Pose& from, const Pose& to, double t0, double t1);
  /// Plans every segment from `start` (the measured pose, or waypoint 0) at t0.
  bool plan(const Pose& start, bool measured, double t0);

  Profile profile_ = Profile::kQuintic;
  std::vector<Pose> waypoints_;  // (m), base frame
  std::vector<double> times_;    // arrival times (m) for quintic, s
  CartesianLimits limits_;
  double start_time_ = 0.0;        // s
  std::vector<Segment> segments_;  // capacity m, preallocated
  std::size_t used_ = 0;           // segments planned
  Pose start_pose_;                // where the path starts
  bool planned_ = false;
};

}  // namespace ganglion::components
