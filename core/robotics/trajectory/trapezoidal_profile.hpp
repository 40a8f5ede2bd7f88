#pragma once
/// @file trapezoidal_profile.hpp
/// Minimum-time rest-to-rest motion under velocity and acceleration limits
/// (trapezoid, or triangle when the cruise velocity is never reached), and
/// its multi-axis synchronisation.

#include "robotics/trajectory/lspb.hpp"
#include "robotics/trajectory/scalar_sample.hpp"
#include "robotics/types/joint_vector.hpp"

#include <vector>

namespace ganglion {

/// Shortest duration (s) to move a distance |D| from rest to rest with
/// |v| <= vmax, |a| <= amax (minimum-time trajectories, Spong et al. 2006,
/// ch. 5). Accelerating at amax for ta = vmax / amax covers
/// vmax^2 / (2 amax); so if |D| >= vmax^2 / amax the profile is a trapezoid,
///   T = |D| / vmax + vmax / amax,
/// otherwise a triangle that peaks at sqrt(|D| amax) after ta = sqrt(|D| / amax):
///   T = 2 sqrt(|D| / amax).
double trapezoid_min_duration(double distance, double vmax, double amax);

/// Rest-to-rest trapezoid of one axis from q0 to qf. With duration 0 it is
/// minimum-time; with a longer duration T it keeps the acceleration amax and
/// lowers the cruise velocity to the smaller root of
///   V^2 - amax T V + amax |D| = 0     (from T = |D| / V + V / amax),
/// which is the LSPB with blend acceleration amax ending at T.
class TrapezoidalProfile {
 public:
  /// Throws std::invalid_argument unless vmax > 0, amax > 0, all finite and
  /// duration is 0 or >= the minimum duration (to 1e-12 relative).
  TrapezoidalProfile(double q0, double qf, double vmax, double amax, double duration = 0.0,
                     double t0 = 0.0);

  /// State at time t (s), clamped. Never allocates.
  ScalarSample sample(double t) const { return lspb_.sample(t); }
  double duration() const { return lspb_.tf() - lspb_.t0(); }  ///< s
  /// True when the cruise velocity is never held (triangular profile).
  bool triangular() const { return 2.0 * lspb_.blend_time() >= duration() * (1.0 - 1e-12); }
  const Lspb& lspb() const { return lspb_; }  ///< the underlying blend profile

 private:
  static Lspb make(double q0, double qf, double vmax, double amax, double duration, double t0);
  Lspb lspb_;
};

/// n axes moving rest to rest, all starting at t0 and ending together at the
/// earliest time the slowest axis allows: T = max_i T_i^min. Every other axis
/// runs the trapezoid of duration T with its own amax (see
/// TrapezoidalProfile). Up to kMaxJoints axes.
class SynchronizedTrapezoid {
 public:
  /// q0, qf, vmax, amax: (n) each, same size. Throws std::invalid_argument on
  /// bad input. duration 0 means the minimum common time.
  SynchronizedTrapezoid(const JointVector& q0, const JointVector& qf, const JointVector& vmax,
                        const JointVector& amax, double duration = 0.0, double t0 = 0.0);

  /// Writes positions, velocities, accelerations (n each) at time t (s).
  /// Never allocates.
  void sample(double t, JointVector& q, JointVector& qd, JointVector& qdd) const;
  double duration() const { return duration_; }                ///< common duration T, s
  int size() const { return static_cast<int>(axes_.size()); }  ///< number of axes
  /// Profile of axis i.
  const TrapezoidalProfile& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }

 private:
  double duration_ = 0.0;
  std::vector<TrapezoidalProfile> axes_;
};

}  // namespace ganglion
