#pragma once
/// @file joint_trajectory.hpp
/// planners.joint_trajectory: a joint-space trajectory through waypoints,
/// planned once at configuration and sampled every tick.

#include <string>
#include <vector>

#include "robotics/trajectory/cubic_spline.hpp"
#include "robotics/trajectory/quintic_polynomial.hpp"
#include "robotics/trajectory/trajectory.hpp"
#include "robotics/trajectory/trapezoidal_profile.hpp"
#include "robotics/types/joint_command.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// A joint trajectory through m >= 2 waypoints of n joints.
///
/// Layout: `waypoints` is row-major, one row of n values per waypoint
/// (m * n entries); the first row is the start. n is `joints`, or the model's
/// joint count when `model` is given. Time: the trajectory clock is
/// t = tick time - `start_time`; before the first waypoint's time the first
/// waypoint is held, after the last the last waypoint is held (zero velocity
/// and acceleration).
///
/// Profiles:
///  - "quintic": one quintic per joint and segment, through the waypoints at
///    the arrival times `times` (m entries, strictly increasing, >= 0). At
///    each waypoint the velocity is zero (rest at every via point) unless
///    `velocities` gives one (same layout as `waypoints`; first and last rows
///    zero); the acceleration there is zero. C2.
///  - "cubic_spline": a C2 cubic spline per joint through the waypoints at
///    `times`, clamped to zero velocity at the first and last waypoint (the
///    via velocities follow from continuity of acceleration). Its
///    acceleration at the first and last waypoint is in general not zero, so
///    the reference's qddot jumps there (to and from the held waypoint).
///  - "trapezoid": rest to rest between consecutive waypoints, each segment
///    the minimum-time trapezoid under `max_velocity` / `max_acceleration`,
///    all joints synchronised to the slowest (SynchronizedTrapezoid).
///  - "jerk_limited": rest to rest between consecutive waypoints, each
///    segment the time-optimal jerk-limited motion under `max_velocity`,
///    `max_acceleration`, `max_jerk`, time-synchronised (JerkLimitedOtg).
/// The limit profiles take no `times`; their segments follow each other
/// directly from t = 0. Limits are per joint (n entries each); an empty one
/// is taken from the model's joint limits (`model` then required, and the
/// limit must be finite). The reference's effort is zero.
class JointTrajectory final : public Component {
 public:
  static constexpr const char* kType = "planners.joint_trajectory";
  static constexpr const char* kDoc =
      "joint trajectory through waypoints: quintic, cubic_spline (times) or trapezoid, "
      "jerk_limited (limits)";
  static std::vector<ParamSpec> param_specs();

  JointTrajectory();
  ~JointTrajectory() override;

  Output<JointCommand> reference{this, "reference", "desired q, qdot, qddot (n); effort zero"};

  /// Total duration: time of the last waypoint on the trajectory clock, s.
  double duration() const { return knot_time_.back(); }
  /// Time of waypoint k on the trajectory clock (s since start_time).
  double waypoint_time(int k) const { return knot_time_[static_cast<std::size_t>(k)]; }
  /// Number of joints n.
  int joints() const { return n_; }
  /// Writes the reference at trajectory time t (s since start_time).
  /// Never allocates.
  void sample(double t, JointCommand& out) const noexcept;

 protected:
  void on_configure(const Params& params) override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  enum class Profile { kQuintic, kCubicSpline, kTrapezoid, kJerkLimited };

  Profile profile_ = Profile::kQuintic;
  int n_ = 0;                                     // joints
  int m_ = 0;                                     // waypoints
  double start_time_ = 0.0;                       // s
  std::vector<double> knot_time_;                 // arrival time of each waypoint (m), s
  JointVector first_, last_;                      // first and last waypoint (n)
  std::vector<QuinticPolynomial> quintic_;        // (m - 1) * n, segment-major
  std::vector<CubicSpline> spline_;               // n
  std::vector<SynchronizedTrapezoid> trapezoid_;  // m - 1
  std::vector<Trajectory<>> jerk_;                // m - 1
};

}  // namespace ganglion::components
