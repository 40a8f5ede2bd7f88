#include "robotics/kinematics/analytic_ik.hpp"

#include <algorithm>
#include <cmath>

namespace ganglion {

bool ik_planar_2r(double a1, double a2, const Eigen::Vector2d& tip, ElbowBranch branch,
                  Eigen::Vector2d& q) {
  const double r2 = tip.squaredNorm();
  double c2 = (r2 - a1 * a1 - a2 * a2) / (2.0 * a1 * a2);
  if (c2 > 1.0 + 1e-12 || c2 < -1.0 - 1e-12) return false;
  c2 = std::clamp(c2, -1.0, 1.0);
  double s2 = std::sqrt(1.0 - c2 * c2);
  if (branch == ElbowBranch::kNegative) s2 = -s2;
  q[1] = std::atan2(s2, c2);
  q[0] = std::atan2(tip.y(), tip.x()) - std::atan2(a2 * s2, a1 + a2 * c2);
  q[0] = std::remainder(q[0], 2.0 * M_PI);
  return true;
}

bool ik_rrp(const RrpDimensions& dims, const Eigen::Vector3d& p, ElbowBranch branch,
            Eigen::Vector3d& q) {
  Eigen::Vector2d planar;
  if (!ik_planar_2r(dims.a1, dims.a2, Eigen::Vector2d(p.x(), p.z() - dims.d0), branch, planar)) {
    return false;
  }
  q << planar[0], planar[1], -p.y() - dims.l3;
  return true;
}

}  // namespace ganglion
