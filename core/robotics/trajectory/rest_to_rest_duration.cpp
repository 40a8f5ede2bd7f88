#include "robotics/trajectory/rest_to_rest_duration.hpp"

#include <algorithm>
#include <cmath>

#include "robotics/trajectory/profile_solver.hpp"

namespace ganglion {

double rest_to_rest_duration(double D, const AxisLimits& lim) {
  if (std::abs(D) <= position_tolerance(D)) return 0.0;
  // Towards positive D: speed up under amax (A), slow down under -amin (B);
  // negative D is the mirror image.
  const double J = lim.jmax, V = D > 0.0 ? lim.vmax : -lim.vmin;
  const double A = D > 0.0 ? lim.amax : -lim.amin, B = D > 0.0 ? -lim.amin : lim.amax;
  const double d = std::abs(D);
  // Time from rest to rest at peak velocity vp under acceleration limit c:
  // a trapezoid in acceleration if vp >= c^2 / J, a triangle otherwise; by
  // symmetry it covers vp t / 2.
  auto side = [J](double vp, double c) {
    return vp >= c * c / J ? vp / c + c / J : 2.0 * std::sqrt(vp / J);
  };
  auto dist = [&](double vp) { return 0.5 * vp * (side(vp, A) + side(vp, B)); };
  if (dist(V) <= d) return side(V, A) + side(V, B) + (d - dist(V)) / V;
  // No cruise: the peak vp < V solves dist(vp) = d, dist increasing.
  const double C = std::min(A, B), E = std::max(A, B);
  double vp;
  if (dist(C * C / J) >= d) {
    vp = std::cbrt(0.25 * d * d * J);  // both triangles: 2 vp^1.5 / sqrt(J) = d
  } else if (dist(E * E / J) <= d) {
    // Both trapezoids: (1/A + 1/B) vp^2 / 2 + (A + B) vp / (2 J) = d.
    const double qa = 0.5 * (1.0 / A + 1.0 / B), qb = 0.5 * (A + B) / J;
    vp = 2.0 * d / (qb + std::sqrt(qb * qb + 4.0 * qa * d));
  } else {
    // Trapezoid on the weaker side, triangle on the other; with y = sqrt(vp):
    // F(y) = y^4 / (2 C) + y^3 / sqrt(J) + y^2 C / (2 J) - d, convex and
    // increasing for y > 0, so Newton from the bracket's upper end descends
    // monotonically onto the root.
    const double sJ = std::sqrt(J);
    double y = E / sJ;
    for (int it = 0; it < 60; ++it) {
      const double y2 = y * y;
      const double F = y2 * y2 / (2.0 * C) + y2 * y / sJ + y2 * C / (2.0 * J) - d;
      const double dF = 2.0 * y2 * y / C + 3.0 * y2 / sJ + y * C / J;
      const double step = F / dF;
      y -= step;
      if (!(std::abs(step) > 1e-15 * y)) break;
    }
    vp = y * y;
  }
  return side(vp, A) + side(vp, B);
}

}  // namespace ganglion
