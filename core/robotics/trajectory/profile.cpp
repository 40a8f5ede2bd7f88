#include "robotics/trajectory/profile.hpp"

#include <algorithm>
#include <cassert>

namespace ganglion::trajectory {

void Profile::reset(double p0, double v0, double a0) {
  n = 0;
  duration = 0.0;
  p[0] = p0;
  v[0] = v0;
  a[0] = a0;
}

void Profile::push(double dt, double jk) {
  assert(n < kMaxSegments);
  dt = std::max(dt, 0.0);
  t[n] = dt;
  j[n] = jk;
  const ScalarSample e = integrate(p[n], v[n], a[n], jk, dt);
  p[n + 1] = e.position;
  v[n + 1] = e.velocity;
  a[n + 1] = e.acceleration;
  duration += dt;
  ++n;
}

ScalarSample Profile::at(double time) const {
  if (time <= 0.0) {
    ScalarSample s;
    s.position = p[0];
    s.velocity = v[0];
    s.acceleration = a[0];
    s.jerk = n > 0 ? j[0] : 0.0;
    return s;
  }
  double start = 0.0;
  for (int k = 0; k < n; ++k) {
    if (time < start + t[k]) return integrate(p[k], v[k], a[k], j[k], time - start);
    start += t[k];
  }
  ScalarSample s = integrate(p[n], v[n], a[n], 0.0, time - start);
  s.jerk = 0.0;
  return s;
}

void Profile::velocity_range(double& lo, double& hi) const {
  lo = hi = v[0];
  for (int k = 0; k < n; ++k) {
    lo = std::min(lo, v[k + 1]);
    hi = std::max(hi, v[k + 1]);
    // a(s) = a_k + j_k s vanishes inside the segment: a velocity extremum.
    if (j[k] != 0.0) {
      const double s = -a[k] / j[k];
      if (s > 0.0 && s < t[k]) {
        const double ve = v[k] - 0.5 * a[k] * a[k] / j[k];
        lo = std::min(lo, ve);
        hi = std::max(hi, ve);
      }
    }
  }
}

}  // namespace ganglion::trajectory
