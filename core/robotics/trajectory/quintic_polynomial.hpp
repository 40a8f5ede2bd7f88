#pragma once
/// @file quintic_polynomial.hpp
/// Quintic polynomial between two instants with position, velocity and
/// acceleration boundary conditions (Siciliano et al. 2009, ch. 4; Spong et al. 2006, ch. 5).

#include "robotics/trajectory/scalar_sample.hpp"

namespace ganglion {

/// Boundary state of one axis for a quintic: position, velocity, acceleration.
struct BoundaryState {
  double position = 0.0;      ///< rad or m
  double velocity = 0.0;      ///< rad/s or m/s
  double acceleration = 0.0;  ///< rad/s^2 or m/s^2
};

/// q(t) = sum_k c_k s^k (k = 0..5), s = t - t0, on [t0, tf].
///
/// Spong et al. 2006 give the 6x6 boundary system in absolute time. Expanded around t0 with
/// h = tf - t0, D = qf - q0 it solves in closed form:
///   c0 = q0, c1 = v0, c2 = a0 / 2,
///   c3 = ( 20 D - (8 vf + 12 v0) h - (3 a0 -   af) h^2) / (2 h^3),
///   c4 = (-30 D + (14 vf + 16 v0) h + (3 a0 - 2 af) h^2) / (2 h^4),
///   c5 = ( 12 D - 6 (vf + v0) h     - (a0 -    af) h^2) / (2 h^5).
class QuinticPolynomial {
 public:
  /// Boundary states at t0 and tf (s). Throws std::invalid_argument unless
  /// tf > t0 and all values are finite.
  QuinticPolynomial(double t0, double tf, const BoundaryState& start, const BoundaryState& end);

  /// State at time t (s); t is clamped to [t0, tf]. Never allocates or throws.
  ScalarSample sample(double t) const;

  double t0() const { return t0_; }  ///< start time, s
  double tf() const { return tf_; }  ///< end time, s
  /// Coefficient c_k of s^k, s = t - t0 (k = 0..5).
  double coefficient(int k) const { return c_[k]; }

 private:
  double t0_, tf_;
  double c_[6];
};

}  // namespace ganglion
