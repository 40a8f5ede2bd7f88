#include "robotics/trajectory/axis_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robotics/trajectory/profile_solver.hpp"

namespace ganglion {

ScalarSample AxisMotion::at(double t) const {
  const ScalarSample u = upper.at(t);
  if (weight == 1.0) return u;
  const ScalarSample d = lower.at(t);
  const double w = weight, r = 1.0 - weight;
  return ScalarSample{w * u.position + r * d.position, w * u.velocity + r * d.velocity,
                      w * u.acceleration + r * d.acceleration, w * u.jerk + r * d.jerk};
}

double fixed_duration_motion(double T, const AxisState& s, const AxisState& target,
                             const AxisLimits& l, AxisMotion& out) {
  // Fact (1) of profile_solver.hpp: with Pmin <= pf <= Pmax the blend
  // w x_max + (1 - w) x_min, w = (pf - Pmin) / (Pmax - Pmin), ends at pf,
  // and it obeys every limit because both extremal profiles do.
  const bool has_upper = max_displacement_profile(T, s, target.v, target.a, l, out.upper);
  const bool has_lower = min_displacement_profile(T, s, target.v, target.a, l, out.lower);
  if (!has_upper && !has_lower) return std::numeric_limits<double>::infinity();
  if (!has_upper || !has_lower) {
    // Only one shape of duration T exists: on the edge of a sliver of
    // reachable durations (the velocity transfer's jump at the direct ramp,
    // where a re-planned DoF that follows its ramp ends), within rounding of
    // T. That profile alone is the motion; its end error is reported.
    if (!has_upper) out.upper = out.lower;
    out.weight = 1.0;
    return std::abs(out.upper.p[out.upper.n] - target.p);
  }
  const double pu = out.upper.p[out.upper.n], pl = out.lower.p[out.lower.n];
  const double span = pu - pl;
  // Any two admissible profiles blend; normally pu >= pl, but next to a
  // sliver of reachable durations the maximiser's formulas can return a
  // valid but non-extremal shape that ends below the minimiser (by ~1e-8).
  // The same formula then still picks the blend, or the end nearer the
  // target, for either order.
  double w = 1.0;
  if (span != 0.0) w = std::clamp((target.p - pl) / span, 0.0, 1.0);
  out.weight = w;
  const double reached = w * pu + (1.0 - w) * pl;
  return std::abs(reached - target.p);
}

}  // namespace ganglion
