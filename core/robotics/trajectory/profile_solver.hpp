#pragma once
/// @file profile_solver.hpp
/// The one-DoF mathematics of the jerk-limited generator: minimum-time
/// velocity transfers (velocity_transfer.hpp), the extremal (largest and
/// smallest displacement) profiles of a fixed duration, the set of feasible
/// durations with its blocked intervals (this header), the closed-form
/// minimum duration of rest-to-rest moves (rest_to_rest_duration.hpp), and
/// the fixed-duration motion used for synchronisation (axis_motion.hpp).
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
///     minimum-time velocity transfers of velocity_transfer.hpp. The
///     minimiser is the mirror image (negate v, a, jerk; swap and negate the
///     limits).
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
/// feasible_durations() first finds (exactly, velocity_transfer.hpp) where
/// (vf, af) is reachable at all, then on each such interval samples
/// f = Pmax - D and g = D - Pmin on a grid (12 points over the problem's
/// own time scale, 12 more up to Tc, each part quadratically spaced),
/// refines the sign changes of each of f and g separately by bracketed root
/// finding (Illinois), solves their linear tails exactly, and intersects the
/// two sets. Treating f and g separately matters: each varies slowly, but
/// the window where both are non-negative can be far narrower than the grid
/// (a DoF that must arrive exactly between "not far enough" and "already
/// overshooting"). The result is a list of intervals
/// [lo_0, hi_0], ..., [lo_k, +inf); lo_0 is the minimum duration and the
/// gaps between intervals are the blocked durations, including those where
/// (vf, af) itself is unreachable.
///
/// Known limitation: a sign change of f or g and back inside one grid cell
/// is missed. The result is then still a valid trajectory (the synchroniser
/// checks every DoF at the chosen duration exactly and moves on if one
/// fails), but not the fastest one. The optimality test's brute force finds
/// this in about 1 of 10^4 problems with far-away limits (features much
/// narrower than Tc); the re-planning tests have not shown it on the
/// benchmark distribution.

#include "robotics/trajectory/profile.hpp"
#include "robotics/trajectory/rest_to_rest_duration.hpp"
#include "robotics/trajectory/velocity_transfer.hpp"

namespace ganglion {

/// Final-position tolerance (unit) for a DoF moving a distance D: a plan is
/// accepted when it ends this close to its target. The same bound decides
/// whether a single-point feasible duration (where the extremal profiles
/// coincide) counts, so a state that lies on an accepted plan is always
/// accepted again when re-planned from.
inline double position_tolerance(double D) {
  return 5e-10 * (1.0 + (D < 0.0 ? -D : D));
}

/// The profile of duration T from `start` ending with (vf, af) that ends
/// furthest in the positive direction. False if no profile of duration T
/// reaches (vf, af) (T below the minimum transfer time).
bool max_displacement_profile(double T, const AxisState& start, double vf, double af,
                              const AxisLimits& lim, Profile& out);
/// Mirror image of max_displacement_profile: ends furthest in the negative direction.
bool min_displacement_profile(double T, const AxisState& start, double vf, double af,
                              const AxisLimits& lim, Profile& out);

/// Feasible durations for a position target; false if none was found
/// (which valid input never produces).
bool feasible_durations(const AxisState& start, const AxisState& target, const AxisLimits& lim,
                        FeasibleDurations& out);

/// Only the minimum duration (lo[0] of feasible_durations), s. Rest-to-rest
/// problems (v0 = a0 = vf = af = 0) use rest_to_rest_duration(); the others
/// minimum_duration_search(). False if none was found.
bool minimum_duration(const AxisState& start, const AxisState& target, const AxisLimits& lim,
                      double& T);

/// The minimum duration of any problem by the grid walk of
/// feasible_durations(), stopping at the first feasible cell. False if none.
bool minimum_duration_search(const AxisState& start, const AxisState& target, const AxisLimits& lim,
                             double& T);

}  // namespace ganglion
