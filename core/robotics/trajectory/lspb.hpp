#pragma once
/// @file lspb.hpp
/// Linear segment with parabolic blends (Siciliano et al. 2009, ch. 4;
/// Spong, Hutchinson and Vidyasagar, sec. 5.5.2): rest to rest in a given
/// time with a chosen cruise velocity.

#include "robotics/trajectory/scalar_sample.hpp"

namespace ganglion {

/// Velocity-trapezoid from (q0, rest) at t0 to (qf, rest) at tf: constant
/// acceleration alpha for a blend time tb, cruise at velocity V, constant
/// deceleration -alpha for tb. With T = tf - t0 and D = qf - q0, continuity
/// of position at the end of the cruise gives
///   tb = (V T - D) / V,   alpha = V / tb,
/// which needs |D| / T < |V| <= 2 |D| / T (V = 2 D / T is the triangle,
/// tb = T / 2) and sign(V) = sign(D).
class Lspb {
 public:
  /// Throws std::invalid_argument if tf <= t0, or V is outside the range above
  /// (for D = 0 the profile is a constant and V is ignored).
  Lspb(double t0, double tf, double q0, double qf, double cruise_velocity);

  /// State at time t (s), clamped to [t0, tf]. Jerk is reported as zero
  /// (it is a Dirac impulse at the four blend corners). Never allocates.
  ScalarSample sample(double t) const;

  double t0() const { return t0_; }                 ///< s
  double tf() const { return tf_; }                 ///< s
  double blend_time() const { return tb_; }         ///< tb, s
  double cruise_velocity() const { return v_; }     ///< V, rad/s or m/s
  double blend_acceleration() const { return a_; }  ///< alpha, rad/s^2 or m/s^2

 private:
  double t0_, tf_, q0_, qf_;
  double v_ = 0.0, a_ = 0.0, tb_ = 0.0;
};

}  // namespace ganglion
