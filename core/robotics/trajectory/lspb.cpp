#include "robotics/trajectory/lspb.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ganglion {

Lspb::Lspb(double t0, double tf, double q0, double qf, double cruise_velocity)
    : t0_(t0), tf_(tf), q0_(q0), qf_(qf) {
  if (!(std::isfinite(t0) && std::isfinite(tf) && std::isfinite(q0) && std::isfinite(qf) &&
        std::isfinite(cruise_velocity))) {
    throw std::invalid_argument("Lspb: arguments must be finite");
  }
  if (!(tf > t0)) throw std::invalid_argument("Lspb: expected tf > t0");
  const double T = tf - t0;
  const double d = qf - q0;
  if (d == 0.0) {
    tb_ = 0.5 * T;
    return;
  }
  const double v = cruise_velocity;
  const double lo = std::abs(d) / T, hi = 2.0 * std::abs(d) / T;
  if (!(v * d > 0.0 && std::abs(v) > lo && std::abs(v) <= hi * (1.0 + 1e-12))) {
    throw std::invalid_argument("Lspb: cruise velocity " + std::to_string(v) +
                                " must have the sign of the motion and magnitude in (" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  v_ = v;
  tb_ = std::min((v * T - d) / v, 0.5 * T);
  a_ = v / tb_;
}

ScalarSample Lspb::sample(double t) const {
  const double s = std::clamp(t, t0_, tf_) - t0_;
  const double T = tf_ - t0_;
  ScalarSample out;
  if (a_ == 0.0) {
    out.position = q0_;
    return out;
  }
  if (s < tb_) {
    out.position = q0_ + 0.5 * a_ * s * s;
    out.velocity = a_ * s;
    out.acceleration = a_;
  } else if (s <= T - tb_) {
    out.position = q0_ + 0.5 * a_ * tb_ * tb_ + v_ * (s - tb_);
    out.velocity = v_;
  } else {
    const double r = T - s;  // time left
    out.position = qf_ - 0.5 * a_ * r * r;
    out.velocity = a_ * r;
    out.acceleration = -a_;
  }
  return out;
}

}  // namespace ganglion
