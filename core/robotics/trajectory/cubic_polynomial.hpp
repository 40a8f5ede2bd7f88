#pragma once
/// @file cubic_polynomial.hpp
/// Cubic polynomial between two instants with position and velocity boundary
/// conditions (Siciliano et al. 2009, ch. 4; Spong et al. 2006, ch. 5).

#include "robotics/trajectory/scalar_sample.hpp"

namespace ganglion {

/// q(t) = c0 + c1 s + c2 s^2 + c3 s^3 with s = t - t0, on [t0, tf].
///
/// Spong et al. 2006 write the boundary conditions as a 4x4 system in the absolute
/// time t; we expand the polynomial around t0 instead, which is the same
/// curve but keeps the system well conditioned for large t0. With
/// h = tf - t0 and D = qf - q0 the system solves in closed form:
///   c0 = q0, c1 = v0,
///   c2 = (3 D - (2 v0 + vf) h) / h^2,
///   c3 = (-2 D + (v0 + vf) h) / h^3.
class CubicPolynomial {
 public:
  /// Position q0, qf (rad or m) and velocity v0, vf (rad/s or m/s) at t0 and
  /// tf (s). Throws std::invalid_argument unless tf > t0 and all are finite.
  CubicPolynomial(double t0, double tf, double q0, double v0, double qf, double vf);

  /// State at time t (s); t is clamped to [t0, tf]. Never allocates or throws.
  ScalarSample sample(double t) const;

  double t0() const { return t0_; }  ///< start time, s
  double tf() const { return tf_; }  ///< end time, s
  /// Coefficient c_k of s^k, s = t - t0 (k = 0..3).
  double coefficient(int k) const { return c_[k]; }

 private:
  double t0_, tf_;
  double c_[4];
};

}  // namespace ganglion
