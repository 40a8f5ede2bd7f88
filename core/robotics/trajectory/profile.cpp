#include "robotics/trajectory/profile.hpp"

#include <algorithm>

namespace ganglion {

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

}  // namespace ganglion
