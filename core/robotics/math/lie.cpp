#include "robotics/math/lie.hpp"

#include <cmath>

namespace ganglion {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return S;
}

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w) {
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  // Coefficients of Rodrigues' formula; below 1e-4 rad their Taylor series
  // are exact to double precision (next terms ~ t^4/120 ~ 1e-18).
  double a = 0.0;  // sin(t)/t
  double b = 0.0;  // (1 - cos t)/t^2
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  const Eigen::Matrix3d W = skew(w);
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q_in) {
  // q = (cos(t/2), sin(t/2) u). Pick the hemisphere w >= 0 so that t <= pi,
  // then t = 2 atan2(|v|, w), which is well conditioned everywhere.
  Eigen::Quaterniond q = q_in;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v / q.w();  // t ~ 2 s, first order exact here
  const double t = 2.0 * std::atan2(s, q.w());
  return (t / s) * v;
}

Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) {
  return quaternion_log(Eigen::Quaterniond(R));
}

Eigen::Isometry3d se3_exp(const Vector6d& xi) {
  const Eigen::Vector3d v = xi.head<3>();
  const Eigen::Vector3d w = xi.tail<3>();
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  double b = 0.0;  // (1 - cos t)/t^2
  double c = 0.0;  // (t - sin t)/t^3
  if (t < 1e-4) {
    b = 0.5 - t2 / 24.0;
    c = 1.0 / 6.0 - t2 / 120.0;
  } else {
    b = (1.0 - std::cos(t)) / t2;
    c = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d W = skew(w);
  const Eigen::Matrix3d V = Eigen::Matrix3d::Identity() + b * W + c * W * W;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = so3_exp(w);
  T.translation() = V * v;
  return T;
}

Vector6d se3_log(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d w = so3_log(T.linear());
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  // V^-1 = I - 1/2 [w]x + k [w]x^2, k = (1 - t sin t / (2 (1 - cos t))) / t^2 (Modern
  // Robotics 3.92).
  double k = 0.0;
  if (t < 1e-4) {
    k = 1.0 / 12.0 + t2 / 720.0;
  } else {
    k = (1.0 - t * std::sin(t) / (2.0 * (1.0 - std::cos(t)))) / t2;
  }
  const Eigen::Matrix3d W = skew(w);
  const Eigen::Matrix3d Vinv = Eigen::Matrix3d::Identity() - 0.5 * W + k * W * W;
  Vector6d xi;
  xi.head<3>() = Vinv * T.translation();
  xi.tail<3>() = w;
  return xi;
}

}  // namespace ganglion
