#include "robotics/trajectory/cubic_polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ganglion {

CubicPolynomial::CubicPolynomial(double t0, double tf, double q0, double v0, double qf, double vf)
    : t0_(t0), tf_(tf) {
  if (!(std::isfinite(t0) && std::isfinite(tf) && std::isfinite(q0) && std::isfinite(v0) &&
        std::isfinite(qf) && std::isfinite(vf))) {
    throw std::invalid_argument("CubicPolynomial: boundary conditions must be finite");
  }
  if (!(tf > t0)) {
    throw std::invalid_argument("CubicPolynomial: expected tf > t0, found t0 = " +
                                std::to_string(t0) + ", tf = " + std::to_string(tf));
  }
  const double h = tf - t0;
  const double d = qf - q0;
  c_[0] = q0;
  c_[1] = v0;
  c_[2] = (3.0 * d - (2.0 * v0 + vf) * h) / (h * h);
  c_[3] = (-2.0 * d + (v0 + vf) * h) / (h * h * h);
}

ScalarSample CubicPolynomial::sample(double t) const {
  const double s = std::clamp(t, t0_, tf_) - t0_;
  ScalarSample out;
  out.position = c_[0] + s * (c_[1] + s * (c_[2] + s * c_[3]));
  out.velocity = c_[1] + s * (2.0 * c_[2] + s * 3.0 * c_[3]);
  out.acceleration = 2.0 * c_[2] + 6.0 * c_[3] * s;
  out.jerk = 6.0 * c_[3];
  return out;
}

}  // namespace ganglion
