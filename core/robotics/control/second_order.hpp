#pragma once
/// @file second_order.hpp
/// The mass-spring-damper as error dynamics (Ogata 2010): m e'' + d e' + k e = 0.
///
/// A PD law u = k (r - x) - d x' on a point mass m x'' = u gives exactly this
/// closed loop for the error e = x - r after a step of the reference r, so a
/// gain choice (k, d) is a choice of natural frequency and damping ratio:
///     omega_n = sqrt(k / m),   zeta = d / (2 sqrt(k m)).
/// Critical damping (zeta = 1) is d = 2 sqrt(k m). (Some lecture slides
/// write sqrt(2 k m); that is a slip: the characteristic polynomial
/// m s^2 + d s + k has a double root exactly when d^2 = 4 k m.)

#include <cmath>
#include <cstddef>
#include <limits>

namespace ganglion {

/// Damping d (N*s/m) that gives damping ratio `zeta` to stiffness k (N/m) and mass m (kg).
inline double damping_for_ratio(double zeta, double k, double m) {
  return 2.0 * zeta * std::sqrt(k * m);
}

/// Critical damping 2 sqrt(k m), N*s/m.
inline double critical_damping(double k, double m) {
  return damping_for_ratio(1.0, k, m);
}

/// A mass-spring-damper m x'' + d x' + k x = k r.
struct SecondOrderSystem {
  double m = 1.0;  ///< mass, kg
  double k = 1.0;  ///< stiffness, N/m
  double d = 2.0;  ///< damping, N*s/m

  /// Natural frequency sqrt(k/m), rad/s.
  double omega_n() const { return std::sqrt(k / m); }
  /// Damping ratio d / (2 sqrt(k m)).
  double zeta() const { return d / (2.0 * std::sqrt(k * m)); }

  /// Normalised step error e(t) = (x(t) - r) / (x(0) - r) for x(0) != r,
  /// x'(0) = 0: the closed-form free response of the error dynamics,
  /// for the under-, critically and over-damped cases.
  double step_error(double t) const {
    const double w = omega_n();
    const double z = zeta();
    if (std::abs(z - 1.0) < 1e-12) return (1.0 + w * t) * std::exp(-w * t);
    if (z < 1.0) {
      const double wd = w * std::sqrt(1.0 - z * z);
      return std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
    }
    // Real roots s1,2 = -w (z -+ sqrt(z^2 - 1)); e = (s2 e^{s1 t} - s1 e^{s2 t}) / (s2 - s1).
    const double root = std::sqrt(z * z - 1.0);
    const double s1 = -w * (z - root);
    const double s2 = -w * (z + root);
    return (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
  }

  /// Peak overshoot of the step response as a fraction of the step:
  /// exp(-zeta pi / sqrt(1 - zeta^2)) when under-damped, else 0.
  double overshoot() const {
    const double z = zeta();
    if (z >= 1.0) return 0.0;
    return std::exp(-z * M_PI / std::sqrt(1.0 - z * z));
  }

  /// Exact settling time into a band (fraction of the step, e.g. 0.02): the
  /// last time |e(t)| = band, found from the closed form (scan backwards
  /// from a time past which the envelope is inside the band, then bisect).
  /// The textbook 4 / (zeta omega_n) only approximates this.
  double settling_time(double band) const {
    const double w = omega_n();
    const double z = zeta();
    // Past t_hi, |e| < band for sure.
    double t_hi;
    if (z < 1.0) {
      t_hi = -std::log(band * std::sqrt(1.0 - z * z)) / (z * w);
    } else {
      t_hi = 1.0 / w;
      while (std::abs(step_error(t_hi)) > band) t_hi *= 2.0;
    }
    const std::size_t steps = 200000;
    const double dt = t_hi / static_cast<double>(steps);
    double t = t_hi;
    while (t > 0.0 && std::abs(step_error(t)) <= band) t -= dt;
    if (t <= 0.0) return 0.0;
    double lo = t, hi = t + dt;  // |e(lo)| > band >= |e(hi)|
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (std::abs(step_error(mid)) > band ? lo : hi) = mid;
    }
    return hi;
  }
};

/// What a sampled step response shows.
struct StepMetrics {
  double overshoot = 0.0;      ///< (peak beyond target) / step size, >= 0
  double settling_time = 0.0;  ///< s: last exit from the band, interpolated between samples
};

/// Measures overshoot and settling time of samples (t[i], x[i]), i < n, of
/// a step from x0 to target; band is a fraction of the step size.
inline StepMetrics measure_step_response(const double* t, const double* x, std::size_t n, double x0,
                                         double target, double band) {
  StepMetrics m;
  const double scale = x0 - target;  // e = (x - target) / scale starts at 1, as step_error
  double peak = 0.0;
  std::size_t last_out = n;  // index of the last sample outside the band
  for (std::size_t i = 0; i < n; ++i) {
    const double e = (x[i] - target) / scale;  // normalised error
    peak = std::fmax(peak, -e);                // beyond the target has e < 0
    if (std::abs(e) > band) last_out = i;
  }
  m.overshoot = peak;
  if (last_out == n) return m;
  if (last_out + 1 >= n) {
    m.settling_time = std::numeric_limits<double>::infinity();
    return m;
  }
  // Linear interpolation of the band crossing between last_out and last_out + 1.
  const double e0 = std::abs((x[last_out] - target) / scale);
  const double e1 = std::abs((x[last_out + 1] - target) / scale);
  const double f = (e0 - band) / (e0 - e1);
  m.settling_time = t[last_out] + f * (t[last_out + 1] - t[last_out]);
  return m;
}

}  // namespace ganglion
