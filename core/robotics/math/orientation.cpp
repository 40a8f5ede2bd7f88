#include "robotics/math/orientation.hpp"

#include <cmath>

#include "robotics/math/lie.hpp"

namespace ganglion {

namespace {
// Below this, cos(pitch) or sin(theta) counts as zero: the Euler set is singular.
constexpr double kSingular = 1e-12;
}  // namespace

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R) {
  // Third row of Rz(y)Ry(p)Rx(r) is (-sp, cp sr, cp cr); first column is (cy cp, sy cp, -sp).
  const double cp = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cp);
  if (cp < kSingular) {
    // Gimbal lock: yaw := 0, then R(1,1) = cos(roll), R(1,2) = -sin(roll).
    return {std::atan2(-R(1, 2), R(1, 1)), pitch, 0.0};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Matrix3d rotation_from_zyz(const Eigen::Vector3d& zyz) {
  return (Eigen::AngleAxisd(zyz[0], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(zyz[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(zyz[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Vector3d zyz_from_rotation(const Eigen::Matrix3d& R) {
  // Third column is (c(phi)s(theta), s(phi)s(theta), c(theta)); third row is
  // (-s(theta)c(psi), s(theta)s(psi), c(theta)) (Siciliano eq. 2.19-2.20).
  const double st = std::hypot(R(0, 2), R(1, 2));
  const double theta = std::atan2(st, R(2, 2));
  if (st < kSingular) {
    // phi := 0. theta = 0: R = Rz(psi). theta = pi: R = diag(-1,1,-1) Rz(psi).
    const double psi = R(2, 2) > 0.0 ? std::atan2(R(1, 0), R(0, 0)) : std::atan2(R(1, 0), R(1, 1));
    return {0.0, theta, psi};
  }
  return {std::atan2(R(1, 2), R(0, 2)), theta, std::atan2(R(2, 1), -R(2, 0))};
}

Eigen::Matrix3d rpy_rate_map(const Eigen::Vector3d& rpy) {
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Eigen::Matrix3d T;
  T << cy * cp, -sy, 0.0,  //
      sy * cp, cy, 0.0,    //
      -sp, 0.0, 1.0;
  return T;
}

Eigen::Matrix3d zyz_rate_map(const Eigen::Vector3d& zyz) {
  const double cf = std::cos(zyz[0]), sf = std::sin(zyz[0]);
  const double ct = std::cos(zyz[1]), st = std::sin(zyz[1]);
  Eigen::Matrix3d T;
  T << 0.0, -sf, cf * st,  //
      0.0, cf, sf * st,    //
      1.0, 0.0, ct;
  return T;
}

Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R) {
  return so3_log(R_desired * R.transpose());
}

Eigen::Vector3d quaternion_error(const Eigen::Quaterniond& q_desired, const Eigen::Quaterniond& q) {
  // Sign of q is arbitrary: take the error through the shorter way round.
  Eigen::Quaterniond qd = q_desired;
  if (qd.dot(q) < 0.0) qd.coeffs() = -qd.coeffs();
  return q.w() * qd.vec() - qd.w() * q.vec() - qd.vec().cross(q.vec());
}

}  // namespace ganglion
