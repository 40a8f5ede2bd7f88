#pragma once
/// @file velocity_transfer.hpp
/// One DoF without a position target: minimum-time velocity transfers, the
/// durations at which a velocity and acceleration can be reached, and the
/// profile of a given duration (the velocity interface of the generator,
/// and the building blocks of the position solver in profile_solver.hpp).
///
/// It is the construction of profile_solver.hpp one order lower, and exact: for a duration T the
/// velocity changes that end on af form the interval [dv_min(T), dv_max(T)] of the two-ramp
/// profiles meeting at (a0 + af -+ J T) / 2 (clipped to plateaus at amin, amax); its feasible
/// durations can have a blocked gap too. dv_max and dv_min are piecewise
/// quadratic in T, so their crossings of dv are closed-form roots and the
/// feasible set is found without any grid. A feasible T is realised by
/// ramp -> hold at a_p -> ramp, with a_p found by bisection (the velocity
/// change is increasing in a_p, and the family spans [dv_min, dv_max]).

#include "robotics/trajectory/profile.hpp"

namespace ganglion {

/// Limits of one DoF. vmin < 0 < vmax, amin < 0 < amax, jmax > 0.
struct AxisLimits {
  double vmax = 0.0;  ///< unit/s
  double vmin = 0.0;  ///< unit/s
  double amax = 0.0;  ///< unit/s^2
  double amin = 0.0;  ///< unit/s^2
  double jmax = 0.0;  ///< unit/s^3
};

/// Start or target state of one DoF.
struct AxisState {
  double p = 0.0;  ///< position, unit
  double v = 0.0;  ///< velocity, unit/s
  double a = 0.0;  ///< acceleration, unit/s^2
};

/// Three segments (ramp, hold, ramp) of a velocity transfer.
struct Transfer {
  double t[3] = {};       ///< durations, s
  double j[3] = {};       ///< jerks, unit/s^3
  double duration = 0.0;  ///< s
};

/// Minimum-time change from (v0, a0) to (v1, a1) with |jerk| <= jmax and
/// amin <= a <= amax, ignoring position and velocity limits. With
/// dv = v1 - v0 and dv_direct = (a0 + a1) |a1 - a0| / (2 jmax) the velocity
/// change of the direct ramp, the shape is up-down (peak
/// a_p = sqrt((2 J dv + a0^2 + a1^2) / 2)) if dv >= dv_direct, else
/// down-up; a peak beyond a limit becomes a plateau at the limit.
Transfer velocity_transfer(double v0, double a0, double v1, double a1, double amax, double amin,
                           double jmax);

/// Durations at which one DoF can finish: [lo[i], hi[i]], hi[count-1] = +inf.
struct FeasibleDurations {
  static constexpr int kMaxIntervals = 8;
  int count = 0;                  ///< number of intervals
  double lo[kMaxIntervals] = {};  ///< interval starts, s
  double hi[kMaxIntervals] = {};  ///< interval ends, s (last is +inf)
  /// A duration from which every longer one is certainly feasible, found
  /// without the grid (the exact linear tail beyond Tc), s.
  double guaranteed = 0.0;
  /// True if T lies in an interval (widened by tol s on either side).
  bool contains(double T, double tol) const;
  /// Minimum duration (lo[0]), s.
  double minimum() const { return lo[0]; }
};

/// Appends the transfer's three segments to a profile.
inline void append(Profile& out, const Transfer& tr) {
  for (int k = 0; k < 3; ++k) out.push(tr.t[k], tr.j[k]);
}

/// Velocity interface: durations at which (vf, af) can be reached. Not a
/// ray either: with a0 and af both large and positive and a small velocity
/// change, a medium duration forces the acceleration to dip, which adds
/// velocity, until the dip can go negative.
bool velocity_feasible_durations(const AxisState& start, double vf, double af,
                                 const AxisLimits& lim, FeasibleDurations& out);

/// Velocity interface: a profile of duration T >= the minimum transfer time
/// from `start` to (vf, af). False if T is too short or blocked.
bool velocity_fixed_duration(double T, const AxisState& start, double vf, double af,
                             const AxisLimits& lim, Profile& out);

}  // namespace ganglion
