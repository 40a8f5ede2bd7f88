#include "robotics/trajectory/cartesian_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ganglion {

CartesianPath::CartesianPath(const Pose& start, const Pose& end) : start_(start), end_(end) {
  start_.orientation.normalize();
  end_.orientation.normalize();
  if (start_.orientation.dot(end_.orientation) < 0.0) end_.orientation.coeffs() *= -1.0;
  delta_ = end_.position - start_.position;
  length_ = delta_.norm();
  // Relative rotation in A's frame; its angle-axis form gives theta and u.
  const Eigen::AngleAxisd rel(start_.orientation.conjugate() * end_.orientation);
  angle_ = rel.angle();
  axis_body_ = angle_ > 0.0 ? Eigen::Vector3d(rel.axis()) : Eigen::Vector3d::UnitX();
  if (angle_ > M_PI) {  // AngleAxis may return the long way; take the short one
    angle_ = 2.0 * M_PI - angle_;
    axis_body_ = -axis_body_;
  }
  axis_world_ = start_.orientation * axis_body_;
}

CartesianState CartesianPath::at(double s, double sdot, double sddot) const {
  const double u = std::clamp(s, 0.0, 1.0);
  CartesianState out;
  out.pose.position = start_.position + u * delta_;
  out.pose.orientation =
      start_.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(u * angle_, axis_body_));
  out.velocity.linear = delta_ * sdot;
  out.velocity.angular = axis_world_ * (angle_ * sdot);
  out.linear_acceleration = delta_ * sddot;
  out.angular_acceleration = axis_world_ * (angle_ * sddot);
  return out;
}

Result JerkLimitedCartesianMotion::plan(const CartesianPath& path, const CartesianLimits& lim) {
  path_ = path;
  const double L = path.length(), th = path.angle();
  // s in [0, 1] drives both coordinates: l = L s, phi = theta s. The limits
  // on l and phi become limits on s; the tighter of the two binds.
  auto bound = [&](double lin, double ang) {
    double b = std::numeric_limits<double>::infinity();
    if (L > 0.0) b = std::min(b, lin / L);
    if (th > 0.0) b = std::min(b, ang / th);
    return std::isfinite(b) ? b : 1.0;  // nothing moves: any positive limit
  };
  InputParameter<1> in;
  in.target_position[0] = (L > 0.0 || th > 0.0) ? 1.0 : 0.0;
  in.max_velocity[0] = bound(lim.linear_velocity, lim.angular_velocity);
  in.max_acceleration[0] = bound(lim.linear_acceleration, lim.angular_acceleration);
  in.max_jerk[0] = bound(lim.linear_jerk, lim.angular_jerk);
  const JerkLimitedOtg<1> otg;
  return otg.calculate(in, trajectory_);
}

CartesianState JerkLimitedCartesianMotion::at(double t) const {
  return path_.at(trajectory_.at_time(0, t));
}

}  // namespace ganglion
