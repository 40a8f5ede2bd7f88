#pragma once
/// @file axis_planner.hpp
/// Validation and multi-DoF synchronisation of the jerk-limited generator,
/// on plain arrays so that every JerkLimitedOtg<N> shares one compiled copy.
///
/// Fast path. Each DoF's minimum duration is found alone (a walk over its
/// grid that stops at the first feasible duration); the common duration is
/// T = max(minimum_duration, max_i Tmin_i), and every DoF is built directly
/// at T: its blend misses the target exactly when T is blocked for it (the
/// extremal profiles are exact, so this test needs no grid). If every DoF
/// fits, that is the answer; otherwise the full search below runs.
///
/// Synchronisation (position interface). Each DoF i has a set of feasible
/// durations F_i = [lo_0, hi_0] u ... u [lo_k, inf) (profile_solver.hpp).
/// The synchronised duration is the smallest T >= max(minimum_duration,
/// max_i lo_0(i)) that lies in every F_i. It is either that lower bound or
/// the start lo_m(i) of some DoF's later interval (the first duration after
/// a blocked gap), so the candidates are those values in ascending order and
/// the first one inside every F_i wins. Each DoF then gets the blend of its
/// two extremal profiles of duration T, which ends exactly at its target; a
/// candidate for which some DoF misses its target (a blocked gap narrower
/// than the search grid) is skipped. The DoF that set T moves time-optimally
/// (its blend weight is 0 or 1: an extremal profile).
///
/// Phase synchronisation: if the vectors (pf - p0, v0, a0, vf, af) of all
/// DoFs are parallel to the slowest DoF's, each DoF i becomes
///     x_i(t) = p0_i + k_i (x_r(t) - p0_r),   k_i the ratio of the vectors,
/// provided k_i times the reference's velocity, acceleration and jerk ranges
/// fit DoF i's limits. Otherwise the time-synchronised motion is kept.
///
/// Velocity interface: T = max(minimum_duration, max_i Tv_i) with Tv_i the
/// minimum velocity-transfer time; other DoFs stretch their transfer to T.

#include "robotics/trajectory/axis_motion.hpp"
#include "robotics/trajectory/profile_solver.hpp"
#include "robotics/trajectory/result.hpp"

namespace ganglion {

/// One DoF of a planned trajectory.
struct AxisPlan {
  AxisMotion motion;    ///< this DoF's own motion (unused when reference >= 0)
  int reference = -1;   ///< phase sync: index of the DoF this one scales, else -1
  double scale = 1.0;   ///< k_i of the phase-synchronised copy
  double offset = 0.0;  ///< p0_i - k_i p0_r, unit
};

/// Everything the planner needs, as arrays of n entries.
struct PlanRequest {
  int n = 0;                           ///< number of DoFs, 1..kMaxJoints
  const AxisState* start = nullptr;    ///< current states (n)
  const AxisState* target = nullptr;   ///< target states (n)
  const AxisLimits* limits = nullptr;  ///< limits (n)
  ControlInterface interface = ControlInterface::kPosition;
  Synchronization synchronization = Synchronization::kTime;
  double minimum_duration = 0.0;  ///< s
  /// Remaining duration of the trajectory being followed (s), or <= 0. When
  /// re-planning from a state on that trajectory, this duration is feasible
  /// for every DoF (its remainder is a witness) and, if the targets did not
  /// change, optimal; plan() tries it when it is earlier than the computed
  /// minimum. Near the end of a motion a non-limiting DoF's feasible window
  /// shrinks to a sliver that the grid can miss; the hint keeps re-planning
  /// on the synchronised duration.
  double hint = 0.0;
};

/// Checks the request. kErrorInvalidInput for non-finite values, limits of
/// the wrong sign (need vmin < 0 < vmax, amin < 0 < amax, jmax > 0) or states
/// outside their limits; kErrorUnreachable when a start or target state
/// forces a velocity-limit violation: with a > 0 the velocity still rises by
/// at least a^2 / (2 jmax) before the acceleration can reach zero, so
/// v0 + a0^2 / (2 J) <= vmax is needed (and mirrored for vmin and for the
/// target, which must be approachable: vf - af^2 / (2 J) >= vmin if af > 0).
Result validate(const PlanRequest& req);

/// Plans all DoFs (after validate()). Writes axes[0..n) and the duration (s).
/// Never allocates or throws.
Result plan(const PlanRequest& req, AxisPlan* axes, double& duration);

/// State of DoF i of a plan at time t (s).
ScalarSample sample_axis(const AxisPlan* axes, int i, double t);

}  // namespace ganglion
