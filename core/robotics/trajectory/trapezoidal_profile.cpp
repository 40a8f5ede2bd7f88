#include "robotics/trajectory/trapezoidal_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ganglion {

double trapezoid_min_duration(double distance, double vmax, double amax) {
  const double d = std::abs(distance);
  if (d >= vmax * vmax / amax) return d / vmax + vmax / amax;
  return 2.0 * std::sqrt(d / amax);
}

Lspb TrapezoidalProfile::make(double q0, double qf, double vmax, double amax, double duration,
                              double t0) {
  if (!(std::isfinite(q0) && std::isfinite(qf) && std::isfinite(vmax) && std::isfinite(amax) &&
        std::isfinite(duration) && std::isfinite(t0))) {
    throw std::invalid_argument("TrapezoidalProfile: arguments must be finite");
  }
  if (!(vmax > 0.0 && amax > 0.0)) {
    throw std::invalid_argument(
        "TrapezoidalProfile: expected vmax > 0 and amax > 0, found vmax = " + std::to_string(vmax) +
        ", amax = " + std::to_string(amax));
  }
  const double d = qf - q0;
  const double tmin = trapezoid_min_duration(d, vmax, amax);
  double T = duration;
  if (T == 0.0) {
    T = tmin;
  } else if (T < tmin * (1.0 - 1e-12)) {
    throw std::invalid_argument("TrapezoidalProfile: duration " + std::to_string(duration) +
                                " s is shorter than the minimum " + std::to_string(tmin) + " s");
  }
  T = std::max(T, tmin);
  if (d == 0.0) return Lspb(t0, t0 + (T > 0.0 ? T : 1.0), q0, qf, 0.0);
  // Cruise speed: smaller root of V^2 - amax T V + amax |D| = 0, in a
  // cancellation-free form; clamp the discriminant (zero for the triangle).
  const double disc = std::max(0.0, amax * amax * T * T - 4.0 * amax * std::abs(d));
  const double speed = 2.0 * amax * std::abs(d) / (amax * T + std::sqrt(disc));
  return Lspb(t0, t0 + T, q0, qf, std::copysign(std::min(speed, 2.0 * std::abs(d) / T), d));
}

TrapezoidalProfile::TrapezoidalProfile(double q0, double qf, double vmax, double amax,
                                       double duration, double t0)
    : lspb_(make(q0, qf, vmax, amax, duration, t0)) {}

SynchronizedTrapezoid::SynchronizedTrapezoid(const JointVector& q0, const JointVector& qf,
                                             const JointVector& vmax, const JointVector& amax,
                                             double duration, double t0) {
  const auto n = q0.size();
  if (qf.size() != n || vmax.size() != n || amax.size() != n || n == 0) {
    throw std::invalid_argument(
        "SynchronizedTrapezoid: q0, qf, vmax, amax must have the same "
        "non-zero size, found " +
        std::to_string(q0.size()) + ", " + std::to_string(qf.size()) + ", " +
        std::to_string(vmax.size()) + ", " + std::to_string(amax.size()));
  }
  double T = duration;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(vmax[i] > 0.0 && amax[i] > 0.0)) {
      throw std::invalid_argument("SynchronizedTrapezoid: axis " + std::to_string(i) +
                                  " needs vmax > 0 and amax > 0");
    }
    T = std::max(T, trapezoid_min_duration(qf[i] - q0[i], vmax[i], amax[i]));
  }
  if (T == 0.0) T = 1.0;  // nothing moves: any duration is minimal
  duration_ = T;
  axes_.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) axes_.emplace_back(q0[i], qf[i], vmax[i], amax[i], T, t0);
}

void SynchronizedTrapezoid::sample(double t, JointVector& q, JointVector& qd,
                                   JointVector& qdd) const {
  const Eigen::Index n = size();
  q.resize(n);
  qd.resize(n);
  qdd.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const ScalarSample s = axes_[static_cast<std::size_t>(i)].sample(t);
    q[i] = s.position;
    qd[i] = s.velocity;
    qdd[i] = s.acceleration;
  }
}

}  // namespace ganglion
