#include "robotics/trajectory/axis_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robotics/types/joint_vector.hpp"

namespace ganglion {
namespace {

// Tolerance for states sitting on a limit after a previous cycle's rounding.
constexpr double kStateTol = 1e-9;

// Accepted end error of the fast path, in units of position_tolerance().
constexpr double kEdgeSlack = 10.0;

bool finite(const AxisState& s) {
  return std::isfinite(s.p) && std::isfinite(s.v) && std::isfinite(s.a);
}

// Conservative velocity / acceleration / jerk ranges of a motion.
struct Ranges {
  double vlo, vhi, alo, ahi, jabs;
};

void profile_ranges(const Profile& p, Ranges& r) {
  p.velocity_range(r.vlo, r.vhi);
  r.alo = r.ahi = p.a[0];
  r.jabs = 0.0;
  for (int k = 0; k < p.n; ++k) {
    r.alo = std::min(r.alo, p.a[k + 1]);
    r.ahi = std::max(r.ahi, p.a[k + 1]);
    if (p.t[k] > 0.0) r.jabs = std::max(r.jabs, std::abs(p.j[k]));
  }
}

Ranges motion_ranges(const AxisMotion& m) {
  Ranges u, l;
  profile_ranges(m.upper, u);
  if (m.weight == 1.0) return u;
  profile_ranges(m.lower, l);
  const double w = m.weight, c = 1.0 - w;
  return Ranges{w * u.vlo + c * l.vlo, w * u.vhi + c * l.vhi, w * u.alo + c * l.alo,
                w * u.ahi + c * l.ahi, w * u.jabs + c * l.jabs};
}

// Phase synchronisation onto the slowest DoF r (see axis_planner.hpp).
bool try_phase_sync(const PlanRequest& req, int r, AxisPlan* axes) {
  const AxisState& s0 = req.start[r];
  const AxisState& t0 = req.target[r];
  const double xr[5] = {t0.p - s0.p, s0.v, s0.a, t0.v, t0.a};
  double nr = 0.0;
  for (double x : xr) nr += x * x;
  if (!(nr > 0.0)) return false;
  const Ranges rr = motion_ranges(axes[r].motion);
  double scale[kMaxJoints];
  for (int i = 0; i < req.n; ++i) {
    const AxisState& s = req.start[i];
    const AxisState& t = req.target[i];
    const double xi[5] = {t.p - s.p, s.v, s.a, t.v, t.a};
    double dot = 0.0, ni = 0.0;
    for (int c = 0; c < 5; ++c) {
      dot += xi[c] * xr[c];
      ni += xi[c] * xi[c];
    }
    const double k = dot / nr;
    double res = 0.0;
    for (int c = 0; c < 5; ++c) res = std::max(res, std::abs(xi[c] - k * xr[c]));
    if (res > 1e-12 * (1.0 + std::sqrt(ni))) return false;
    const AxisLimits& l = req.limits[i];
    const double vlo = k >= 0 ? k * rr.vlo : k * rr.vhi, vhi = k >= 0 ? k * rr.vhi : k * rr.vlo;
    const double alo = k >= 0 ? k * rr.alo : k * rr.ahi, ahi = k >= 0 ? k * rr.ahi : k * rr.alo;
    if (vlo < l.vmin - kStateTol || vhi > l.vmax + kStateTol || alo < l.amin - kStateTol ||
        ahi > l.amax + kStateTol || std::abs(k) * rr.jabs > l.jmax * (1.0 + 1e-12)) {
      return false;
    }
    scale[i] = k;
  }
  for (int i = 0; i < req.n; ++i) {
    if (i == r) continue;
    axes[i].reference = r;
    axes[i].scale = scale[i];
    axes[i].offset = req.start[i].p - scale[i] * s0.p;
  }
  return true;
}

// Builds DoF i's motion of duration T; returns how far it ends from its
// target position (0 for the velocity interface, +inf if T is infeasible).
double build_axis(const PlanRequest& req, int i, double T, AxisPlan& axis) {
  if (req.interface == ControlInterface::kVelocity) {
    axis.motion.weight = 1.0;
    return velocity_fixed_duration(T, req.start[i], req.target[i].v, req.target[i].a, req.limits[i],
                                   axis.motion.upper)
               ? 0.0
               : std::numeric_limits<double>::infinity();
  }
  return fixed_duration_motion(T, req.start[i], req.target[i], req.limits[i], axis.motion);
}

}  // namespace

Result validate(const PlanRequest& req) {
  if (req.n < 1 || req.n > kMaxJoints || !std::isfinite(req.minimum_duration) ||
      req.minimum_duration < 0.0) {
    return Result::kErrorInvalidInput;
  }
  for (int i = 0; i < req.n; ++i) {
    const AxisState& s = req.start[i];
    const AxisState& t = req.target[i];
    const AxisLimits& l = req.limits[i];
    if (!finite(s) || !finite(t)) return Result::kErrorInvalidInput;
    if (!(l.vmax > 0.0 && l.vmin < 0.0 && l.amax > 0.0 && l.amin < 0.0 && l.jmax > 0.0) ||
        !(std::isfinite(l.vmax) && std::isfinite(l.vmin) && std::isfinite(l.amax) &&
          std::isfinite(l.amin) && std::isfinite(l.jmax))) {
      return Result::kErrorInvalidInput;
    }
    const double vt = kStateTol * (1.0 + l.vmax - l.vmin), at = kStateTol * (1.0 + l.amax - l.amin);
    if (s.v > l.vmax + vt || s.v < l.vmin - vt || t.v > l.vmax + vt || t.v < l.vmin - vt ||
        s.a > l.amax + at || s.a < l.amin - at || t.a > l.amax + at || t.a < l.amin - at) {
      return Result::kErrorInvalidInput;
    }
    const double J2 = 2.0 * l.jmax;
    if ((s.a > 0.0 && s.v + s.a * s.a / J2 > l.vmax + vt) ||
        (s.a < 0.0 && s.v - s.a * s.a / J2 < l.vmin - vt) ||
        (t.a < 0.0 && t.v + t.a * t.a / J2 > l.vmax + vt) ||
        (t.a > 0.0 && t.v - t.a * t.a / J2 < l.vmin - vt)) {
      return Result::kErrorUnreachable;
    }
  }
  return Result::kWorking;
}

Result plan(const PlanRequest& req, AxisPlan* axes, double& duration) {
  auto misses = [&](int i, double miss) {
    const double D = req.target[i].p - req.start[i].p;
    return !(miss <= position_tolerance(D));
  };
  // Fast path: each DoF's minimum duration only, then every DoF directly at
  // the common duration. Most problems end here; a DoF for which that
  // duration is blocked sends the plan to the full interval search below.
  double tmin[kMaxJoints];
  int slowest = 0;
  for (int i = 0; i < req.n; ++i) {
    axes[i].reference = -1;
    axes[i].scale = 1.0;
    axes[i].offset = 0.0;
    if (req.interface == ControlInterface::kVelocity) {
      const AxisLimits& l = req.limits[i];
      tmin[i] = velocity_transfer(req.start[i].v, req.start[i].a, req.target[i].v, req.target[i].a,
                                  l.amax, l.amin, l.jmax)
                    .duration;
    } else if (!minimum_duration(req.start[i], req.target[i], req.limits[i], tmin[i])) {
      return Result::kErrorSynchronization;
    }
    if (tmin[i] >= tmin[slowest]) slowest = i;
  }
  double T = req.minimum_duration;
  for (int i = 0; i < req.n; ++i) T = std::max(T, tmin[i]);
  if (req.hint > 0.0 && req.hint < T && req.hint >= req.minimum_duration &&
      req.synchronization != Synchronization::kNone) {
    // The hint is earlier than the computed minimum: some DoF's window at
    // the hint was missed. Take it if every DoF fits there.
    bool ok = true;
    for (int i = 0; i < req.n && ok; ++i) {
      ok = build_axis(req, i, req.hint, axes[i]) <=
           kEdgeSlack * position_tolerance(req.target[i].p - req.start[i].p);
    }
    if (ok) {
      duration = req.hint;
      if (req.synchronization == Synchronization::kPhase && req.n > 1 &&
          req.interface == ControlInterface::kPosition) {
        try_phase_sync(req, slowest, axes);
      }
      return Result::kWorking;
    }
  }
  {
    bool ok = true;
    if (T > kMaxDuration) return Result::kErrorTrajectoryDuration;
    duration = 0.0;
    for (int i = 0; i < req.n && ok; ++i) {
      const double Ti = req.synchronization == Synchronization::kNone
                            ? std::max(tmin[i], req.minimum_duration)
                            : T;
      // A DoF that follows an earlier plan of this duration can sit on the
      // edge of its feasible set, short of its target by rounding that the
      // re-planning cycles have accumulated; accept such a DoF here (with
      // its tiny end error) rather than fall back to a much later duration.
      ok = build_axis(req, i, Ti, axes[i]) <=
           kEdgeSlack * position_tolerance(req.target[i].p - req.start[i].p);
      duration = std::max(duration, Ti);
    }
    if (ok) {
      if (req.synchronization == Synchronization::kPhase && req.n > 1 &&
          req.interface == ControlInterface::kPosition) {
        try_phase_sync(req, slowest, axes);
      }
      return Result::kWorking;
    }
  }

  // Full search over every DoF's feasible intervals.
  FeasibleDurations fd[kMaxJoints];
  for (int i = 0; i < req.n; ++i) {
    const bool ok = req.interface == ControlInterface::kVelocity
                        ? velocity_feasible_durations(req.start[i], req.target[i].v,
                                                      req.target[i].a, req.limits[i], fd[i])
                        : feasible_durations(req.start[i], req.target[i], req.limits[i], fd[i]);
    if (!ok) return Result::kErrorSynchronization;
  }

  if (req.synchronization == Synchronization::kNone) {
    duration = 0.0;
    for (int i = 0; i < req.n; ++i) {
      // Own earliest duration not below the minimum duration.
      double Ti = kMaxDuration * 2.0;
      for (int k = 0; k < fd[i].count; ++k) {
        if (fd[i].hi[k] >= req.minimum_duration) {
          Ti = std::max(fd[i].lo[k], req.minimum_duration);
          break;
        }
      }
      if (Ti > kMaxDuration) return Result::kErrorTrajectoryDuration;
      if (misses(i, build_axis(req, i, Ti, axes[i]))) return Result::kErrorSynchronization;
      duration = std::max(duration, Ti);
    }
    return Result::kWorking;
  }

  // Candidate durations: the lower bound and every interval start above it.
  double lower = req.minimum_duration;
  for (int i = 0; i < req.n; ++i) lower = std::max(lower, fd[i].minimum());
  double cand[kMaxJoints * FeasibleDurations::kMaxIntervals + 2];
  int nc = 0;
  cand[nc++] = lower;
  for (int i = 0; i < req.n; ++i) {
    for (int k = 0; k < fd[i].count; ++k) {
      if (fd[i].lo[k] > lower) cand[nc++] = fd[i].lo[k];
    }
  }
  // Last resort, exact: a duration from which every DoF is surely feasible.
  double guaranteed = lower;
  for (int i = 0; i < req.n; ++i) guaranteed = std::max(guaranteed, fd[i].guaranteed);
  cand[nc++] = guaranteed;
  std::sort(cand, cand + nc);
  for (int c = 0; c < nc; ++c) {
    const double T = cand[c];
    if (T > kMaxDuration) return Result::kErrorTrajectoryDuration;
    const double tol = 1e-9 * (1.0 + T);
    bool ok = true;
    for (int i = 0; i < req.n && ok; ++i) ok = fd[i].contains(T, tol);
    for (int i = 0; i < req.n && ok; ++i) ok = !misses(i, build_axis(req, i, T, axes[i]));
    if (!ok) continue;
    duration = T;
    if (req.synchronization == Synchronization::kPhase && req.n > 1 &&
        req.interface == ControlInterface::kPosition) {
      try_phase_sync(req, slowest, axes);
    }
    return Result::kWorking;
  }
  return Result::kErrorSynchronization;
}

ScalarSample sample_axis(const AxisPlan* axes, int i, double t) {
  const AxisPlan& a = axes[i];
  if (a.reference < 0) return a.motion.at(t);
  const ScalarSample r = axes[a.reference].motion.at(t);
  return ScalarSample{a.offset + a.scale * r.position, a.scale * r.velocity,
                      a.scale * r.acceleration, a.scale * r.jerk};
}

}  // namespace ganglion
