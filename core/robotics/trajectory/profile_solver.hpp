#pragma once
/// @file profile_solver.hpp
/// The one-DoF mathematics of the jerk-limited generator: minimum-time
/// velocity transfers, the extremal (largest and smallest displacement)
/// profiles of a fixed duration, the set of feasible durations with its
/// blocked intervals, and the fixed-duration motion used for synchronisation.
///
/// The problem for one DoF. Move from (p0, v0, a0) to (pf, vf, af) with
/// |jerk| <= J, amin <= a <= amax, vmin <= v <= vmax. The dynamics are the
/// triple integrator, linear, and every constraint is convex. Two facts
/// follow, and the whole generator rests on them:
///
/// (1) For a fixed duration T, the set of final positions reachable with the
///     final (vf, af) is an interval [Pmin(T), Pmax(T)]: a convex combination
///     of two admissible jerk signals is admissible and ends at the same
///     combination of positions (and the same vf, af). So "can this DoF
///     finish at exactly T?" is the test Pmin(T) <= pf - p0 <= Pmax(T), and
///     a motion of exactly duration T is the blend
///         x(t) = w x_max(t) + (1 - w) x_min(t),  w = (D - Pmin) / (Pmax - Pmin).
///     The blend obeys every limit because each extremal profile does.
///
/// (2) The extremal profiles have a known shape. Maximising the integral of
///     v over [0, T] (Pontryagin: the jerk costate is a convex parabola in t)
///     gives jerk +J, -J, +J with the constraint arcs in between:
///         +J | hold amax | -J | cruise at vmax (a = 0) | -J | hold amin | +J.
///     With duration T and velocity change dv = vf - v0 fixed, the peak and
///     trough accelerations a_hi, a_lo of the three-ramp shape are determined
///     in closed form (areas under the acceleration ramps):
///         T  = (2 a_hi - a0 - 2 a_lo + af) / J,
///         dv = (2 a_hi^2 - 2 a_lo^2 - a0^2 + af^2) / (2 J),
///     so a_hi - a_lo = S = (J T + a0 - af) / 2 and a_hi + a_lo = Q / S with
///     Q = (2 J dv + a0^2 - af^2) / 2. When a_hi would exceed amax (or a_lo
///     fall below amin) a plateau of unknown length takes its place and one
///     of a_lo, a_hi solves a quadratic; with both plateaus the two lengths
///     solve a 2x2 linear system. If the velocity peak of that shape exceeds
///     vmax, the maximiser instead reaches (vmax, 0) in minimum time, cruises,
///     and leaves (vmax, 0) as late as possible: both transfers are the
///     minimum-time velocity transfers below. The minimiser is the mirror
///     image (negate v, a, jerk; swap and negate the limits).
///
/// The time-optimal duration for one DoF is therefore the smallest T >= Tv
/// (Tv: the minimum time to reach (vf, af) at all) with
///     h(T) = min(Pmax(T) - D, D - Pmin(T)) >= 0.
/// h is continuous. It need not be monotone: for example starting fast
/// towards the target, a short T overshoots nothing, a longer T must brake
/// and come back, and in between no duration works. Those are the blocked
/// intervals. Once both extremal profiles cruise at their velocity limits
/// (T >= Tc), Pmax grows with slope vmax > 0 and Pmin falls with slope
/// vmin < 0, so h is increasing and every longer T is feasible.
/// feasible_durations() samples f = Pmax - D and g = D - Pmin on a grid over
/// [Tv, Tc] (quadratically denser near Tv, where the narrow features are),
/// refines the sign changes of each of f and g separately by bracketed root
/// finding (Illinois), solves their linear tails exactly, and intersects the
/// two sets. Treating f and g separately matters: each varies slowly, but
/// the window where both are non-negative can be far narrower than the grid
/// (a DoF that must arrive exactly between "not far enough" and "already
/// overshooting"). The result is a list of intervals
/// [lo_0, hi_0], ..., [lo_k, +inf); lo_0 is the minimum duration and the
/// gaps between intervals are the blocked durations. Durations for which no
/// profile reaches (vf, af) at all count as blocked too (f = g = -inf). A
/// sign change of f or g inside one grid cell and back can be missed; the
/// synchroniser verifies every DoF at the chosen duration and moves on if
/// one fails.
///
/// Velocity control (no position target) is the same construction one
/// order lower: for a duration T the velocity changes that end on af form
/// the interval [dv_min(T), dv_max(T)] of the two-ramp profiles meeting at
/// (a0 + af -+ J T) / 2 (clipped to plateaus at amin, amax); its feasible
/// durations can have a blocked gap too. A feasible T is realised by
/// ramp -> hold at a_p -> ramp, with a_p found by bisection (the velocity
/// change is increasing in a_p, and the family spans [dv_min, dv_max]).

#include "robotics/trajectory/profile.hpp"

namespace ganglion::trajectory {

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
  double t[3] = {};   ///< durations, s
  double j[3] = {};   ///< jerks, unit/s^3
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

/// The profile of duration T from `start` ending with (vf, af) that ends
/// furthest in the positive direction. False if no profile of duration T
/// reaches (vf, af) (T below the minimum transfer time).
bool max_displacement_profile(double T, const AxisState& start, double vf, double af,
                              const AxisLimits& lim, Profile& out);
/// Mirror image of max_displacement_profile: ends furthest in the negative direction.
bool min_displacement_profile(double T, const AxisState& start, double vf, double af,
                              const AxisLimits& lim, Profile& out);

/// Durations at which one DoF can finish: [lo[i], hi[i]], hi[count-1] = +inf.
struct FeasibleDurations {
  static constexpr int kMaxIntervals = 8;
  int count = 0;                   ///< number of intervals
  double lo[kMaxIntervals] = {};   ///< interval starts, s
  double hi[kMaxIntervals] = {};   ///< interval ends, s (last is +inf)
  /// True if T lies in an interval (widened by tol s on either side).
  bool contains(double T, double tol) const;
  /// Minimum duration (lo[0]), s.
  double minimum() const { return lo[0]; }
};

/// Feasible durations for a position target; false if none was found
/// (which valid input never produces).
bool feasible_durations(const AxisState& start, const AxisState& target, const AxisLimits& lim,
                        FeasibleDurations& out);

/// Only the minimum duration (lo[0] of feasible_durations), found by walking
/// the same grid and stopping at the first feasible cell. False if none.
bool minimum_duration(const AxisState& start, const AxisState& target, const AxisLimits& lim,
                      double& T);

/// A position-controlled DoF over a fixed duration: the blend of the two
/// extremal profiles (see the file comment). weight 1 uses `upper` alone.
struct AxisMotion {
  Profile upper;        ///< maximal-displacement profile of the duration
  Profile lower;        ///< minimal-displacement profile of the duration
  double weight = 1.0;  ///< w in [0, 1]
  /// State at time t (s) since the start.
  ScalarSample at(double t) const;
  double duration() const { return upper.duration; }  ///< s
};

/// Builds the motion of duration T reaching `target`. Returns the final
/// position error (unit) that remains, 0 when T is feasible; +inf if T is
/// below the minimum transfer time.
double fixed_duration_motion(double T, const AxisState& start, const AxisState& target,
                             const AxisLimits& lim, AxisMotion& out);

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

}  // namespace ganglion::trajectory
