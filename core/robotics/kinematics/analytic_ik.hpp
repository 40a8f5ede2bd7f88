#pragma once
/// @file analytic_ik.hpp
/// Closed-form inverse kinematics of two shipped arms: the planar 2R (Siciliano
/// et al. 2009, ch. 2) and the RRP robot (the RRP course report, sec. 1.3), both
/// elbow branches.

#include <Eigen/Core>

namespace ganglion {

/// Which of the two elbow solutions: the sign of sin(q2).
enum class ElbowBranch {
  kPositive,  ///< sin(q2) >= 0
  kNegative,  ///< sin(q2) <= 0
};

/// Planar 2R with link lengths a1, a2 (m): joint angles (rad) putting the tip at
/// (x, y) (m). Law of cosines, c2 = (x^2 + y^2 - a1^2 - a2^2) / (2 a1 a2),
/// q2 = atan2(+-sqrt(1 - c2^2), c2), q1 = atan2(y, x) - atan2(a2 s2, a1 + a2 c2).
/// Returns false (q untouched) if the point is out of reach by more than 1e-12
/// in c2; on the boundary the two branches coincide.
bool ik_planar_2r(double a1, double a2, const Eigen::Vector2d& tip, ElbowBranch branch,
                  Eigen::Vector2d& q);

/// Dimensions of the RRP course report's robot (its DH Table 1), m.
struct RrpDimensions {
  double d0 = 0.5;  ///< height of frame 0 above the base
  double a1 = 0.5;  ///< first link
  double a2 = 0.4;  ///< second link
  double l3 = 0.2;  ///< fixed part of the prismatic link
};

/// RRP robot: (theta1, theta2, d3) (rad, rad, m) placing the end effector at
/// `p` (3, m, base frame). From T_e^b (the RRP course report, sec. 1.2), p_y = -(l3 + d3),
/// so d3 = -p_y - l3 (the report prints p_y + l3, a sign slip); theta1, theta2
/// solve the planar 2R problem for (p_x, p_z - d0). Returns false if out of reach.
bool ik_rrp(const RrpDimensions& dims, const Eigen::Vector3d& p, ElbowBranch branch,
            Eigen::Vector3d& q);

}  // namespace ganglion
