#pragma once
/// @file profile.hpp
/// One degree of freedom of a jerk-limited trajectory: up to seven segments
/// of constant jerk, and the blend of two such profiles that time
/// synchronisation uses.

#include <cassert>

#include "robotics/trajectory/scalar_sample.hpp"

namespace ganglion {

/// Piecewise-cubic motion of one DoF: segment k lasts t[k] >= 0 s with
/// constant jerk j[k]; p, v, a hold the state at the start of each segment
/// (and p[n], v[n], a[n] the state at the end). Plain data, no allocation.
struct Profile {
  static constexpr int kMaxSegments = 7;

  int n = 0;                        ///< number of segments in use
  double t[kMaxSegments] = {};      ///< segment durations, s
  double j[kMaxSegments] = {};      ///< segment jerks, unit/s^3
  double p[kMaxSegments + 1] = {};  ///< position at segment starts, unit
  double v[kMaxSegments + 1] = {};  ///< velocity at segment starts, unit/s
  double a[kMaxSegments + 1] = {};  ///< acceleration at segment starts, unit/s^2
  double duration = 0.0;            ///< sum of t, s

  /// Clears the segments and sets the start state.
  void reset(double p0, double v0, double a0) {
    n = 0;
    duration = 0.0;
    p[0] = p0;
    v[0] = v0;
    a[0] = a0;
  }
  /// Appends a segment of duration dt (clamped at 0) and jerk jk, integrating
  /// the state to its end. At most kMaxSegments in total. Inline: the solver
  /// builds thousands of profiles per plan.
  void push(double dt, double jk) {
    assert(n < kMaxSegments);
    dt = dt > 0.0 ? dt : 0.0;
    t[n] = dt;
    j[n] = jk;
    p[n + 1] = p[n] + dt * (v[n] + dt * (0.5 * a[n] + dt * jk * (1.0 / 6.0)));
    v[n + 1] = v[n] + dt * (a[n] + 0.5 * dt * jk);
    a[n + 1] = a[n] + dt * jk;
    duration += dt;
    ++n;
  }
  /// State at time t (s) since the start; beyond the end the final state is
  /// extrapolated with zero jerk, before the start the initial state is held.
  ScalarSample at(double t) const;
  /// Smallest and largest velocity over the whole profile (unit/s), found at
  /// segment ends and where the acceleration crosses zero inside a segment.
  void velocity_range(double& lo, double& hi) const;
};

/// Integrates one constant-jerk step of length dt from (p, v, a) with jerk jk.
inline ScalarSample integrate(double p, double v, double a, double jk, double dt) {
  ScalarSample s;
  s.position = p + dt * (v + dt * (0.5 * a + dt * jk / 6.0));
  s.velocity = v + dt * (a + 0.5 * dt * jk);
  s.acceleration = a + dt * jk;
  s.jerk = jk;
  return s;
}

}  // namespace ganglion
