#include "robotics/trajectory/quintic_polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ganglion {

QuinticPolynomial::QuinticPolynomial(double t0, double tf, const BoundaryState& start,
                                     const BoundaryState& end)
    : t0_(t0), tf_(tf) {
  const double values[] = {
      t0,           tf,           start.position,  start.velocity, start.acceleration,
      end.position, end.velocity, end.acceleration};
  for (double x : values) {
    if (!std::isfinite(x)) {
      throw std::invalid_argument("QuinticPolynomial: boundary conditions must be finite");
    }
  }
  if (!(tf > t0)) {
    throw std::invalid_argument("QuinticPolynomial: expected tf > t0, found t0 = " +
                                std::to_string(t0) + ", tf = " + std::to_string(tf));
  }
  const double h = tf - t0;
  const double h2 = h * h;
  const double d = end.position - start.position;
  const double v0 = start.velocity, vf = end.velocity;
  const double a0 = start.acceleration, af = end.acceleration;
  c_[0] = start.position;
  c_[1] = v0;
  c_[2] = 0.5 * a0;
  c_[3] = (20.0 * d - (8.0 * vf + 12.0 * v0) * h - (3.0 * a0 - af) * h2) / (2.0 * h2 * h);
  c_[4] = (-30.0 * d + (14.0 * vf + 16.0 * v0) * h + (3.0 * a0 - 2.0 * af) * h2) / (2.0 * h2 * h2);
  c_[5] = (12.0 * d - 6.0 * (vf + v0) * h - (a0 - af) * h2) / (2.0 * h2 * h2 * h);
}

ScalarSample QuinticPolynomial::sample(double t) const {
  const double s = std::clamp(t, t0_, tf_) - t0_;
  ScalarSample out;
  out.position = c_[0] + s * (c_[1] + s * (c_[2] + s * (c_[3] + s * (c_[4] + s * c_[5]))));
  out.velocity =
      c_[1] + s * (2.0 * c_[2] + s * (3.0 * c_[3] + s * (4.0 * c_[4] + s * 5.0 * c_[5])));
  out.acceleration = 2.0 * c_[2] + s * (6.0 * c_[3] + s * (12.0 * c_[4] + s * 20.0 * c_[5]));
  out.jerk = 6.0 * c_[3] + s * (24.0 * c_[4] + s * 60.0 * c_[5]);
  return out;
}

}  // namespace ganglion
