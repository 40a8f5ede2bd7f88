#pragma once
/// @file cartesian_path.hpp
/// SE(3) paths: a straight line in position with a shortest-arc quaternion
/// slerp in orientation, time-scaled by any 1-D profile, and a jerk-limited
/// version driven by the online generator on path length and rotation angle.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robotics/trajectory/jerk_limited_otg.hpp"
#include "robotics/trajectory/scalar_sample.hpp"
#include "robotics/types/spatial.hpp"

namespace ganglion {

/// Pose, velocity and acceleration of a frame on a Cartesian path, all in the
/// world (base) frame.
struct CartesianState {
  Pose pose;       ///< position (3), m; orientation
  Twist velocity;  ///< linear (3) m/s, angular (3) rad/s
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();   ///< (3), m/s^2
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< (3), rad/s^2
};

/// Geometric path from pose A to pose B parametrised by s in [0, 1]:
///   p(s) = p_A + s (p_B - p_A),
///   q(s) = q_A * exp(s * log(q_A^-1 q_B)),
/// where q_B is first negated if q_A . q_B < 0, so the rotation takes the
/// shortest arc (angle theta in [0, pi]). The rotation axis u (body frame of
/// A) is fixed, so in the world frame the angular velocity is
/// omega = theta R_A u sdot and the angular acceleration theta R_A u sddot.
class CartesianPath {
 public:
  /// Orientations need not be normalised; they are normalised here.
  CartesianPath(const Pose& start, const Pose& end);

  /// State at path parameter s (clamped to [0, 1]) moving with ds/dt = sdot
  /// (1/s) and d2s/dt2 = sddot (1/s^2). Never allocates.
  CartesianState at(double s, double sdot = 0.0, double sddot = 0.0) const;
  /// State when s(t) comes from a profile sample (position = s, ...).
  CartesianState at(const ScalarSample& s) const {
    return at(s.position, s.velocity, s.acceleration);
  }

  double length() const { return length_; }  ///< |p_B - p_A|, m
  double angle() const { return angle_; }    ///< shortest rotation angle theta, rad
  const Pose& start() const { return start_; }
  const Pose& end() const { return end_; }

 private:
  Pose start_, end_;            // end_ orientation on the same hemisphere as start_
  Eigen::Vector3d delta_;       // p_B - p_A (3), m
  Eigen::Vector3d axis_world_;  // unit rotation axis in the world frame (3)
  Eigen::Vector3d axis_body_;   // same axis in A's frame (3)
  double length_ = 0.0, angle_ = 0.0;
};

/// A CartesianPath time-scaled by a 1-D profile from s = 0 to s = 1, e.g.
/// QuinticPolynomial(0, T, {0, 0, 0}, {1, 0, 0}), TrapezoidalProfile(0, 1, ...)
/// or Lspb: any type with `ScalarSample sample(double t) const`.
template <typename Profile1D>
CartesianState sample(const CartesianPath& path, const Profile1D& scaling, double t) {
  return path.at(scaling.sample(t));
}

/// Limits of a jerk-limited Cartesian motion: translation along the line and
/// rotation about the fixed axis, each symmetric.
struct CartesianLimits {
  double linear_velocity = 0.0;       ///< m/s, > 0
  double linear_acceleration = 0.0;   ///< m/s^2, > 0
  double linear_jerk = 0.0;           ///< m/s^3, > 0
  double angular_velocity = 0.0;      ///< rad/s, > 0
  double angular_acceleration = 0.0;  ///< rad/s^2, > 0
  double angular_jerk = 0.0;          ///< rad/s^3, > 0
};

/// Rest-to-rest motion along a CartesianPath, jerk-limited and time-optimal.
/// The generator moves the path parameter s from 0 to 1; the travelled
/// length l = L s (m) and turned angle phi = theta s (rad) inherit its
/// derivatives, so the translation limits bound s by (v, a, j) / L and the
/// rotation limits by (omega, alpha, zeta) / theta, and the tighter one
/// binds. Both coordinates therefore end together and stay on the geometric
/// path at every instant (what phase synchronisation of (l, phi) would give,
/// but valid for every pair of limits).
class JerkLimitedCartesianMotion {
 public:
  /// Plans the motion. Returns kWorking or an error code (e.g. limits <= 0).
  /// Never allocates or throws.
  Result plan(const CartesianPath& path, const CartesianLimits& limits);

  /// State at time t (s) since the start; valid after plan() succeeded.
  CartesianState at(double t) const;
  double duration() const { return trajectory_.duration(); }       ///< s
  const Trajectory<1>& trajectory() const { return trajectory_; }  ///< s(t) trajectory

 private:
  CartesianPath path_{Pose{}, Pose{}};
  Trajectory<1> trajectory_;
};

}  // namespace ganglion
