// SO(3)/SE(3) exp and log against Eigen's matrix exponential of the 4x4 twist
// matrix (unsupported/MatrixFunctions, a Pade approximant: an independent algorithm).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <unsupported/Eigen/MatrixFunctions>

#include "robotics/math/lie.hpp"
#include "support/test_options.hpp"

namespace {

Eigen::Matrix4d hat(const ganglion::Vector6d& xi) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  X.topLeftCorner<3, 3>() = ganglion::skew(xi.tail<3>());
  X.topRightCorner<3, 1>() = xi.head<3>();
  return X;
}

}  // namespace

TEST_CASE("skew is the cross product") {
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(-0.7, 0.1, 0.5);
  CHECK((ganglion::skew(a) * b - a.cross(b)).norm() < 1e-15);
}

TEST_CASE("so3_exp matches AngleAxis, small angles included") {
  std::mt19937_64 gen(ganglion::test::options().seed + 11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double scale : {1e-9, 1e-5, 1e-4, 1e-3, 0.5, 2.0, 3.1}) {
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d(n(gen), n(gen), n(gen)).normalized();
      const Eigen::Vector3d w = scale * axis;
      const Eigen::Matrix3d R = Eigen::AngleAxisd(scale, axis).toRotationMatrix();
      CHECK((ganglion::so3_exp(w) - R).norm() < 1e-14);
    }
  }
}

TEST_CASE("se3_exp equals the matrix exponential; se3_log inverts it") {
  std::mt19937_64 gen(ganglion::test::options().seed + 12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto count = ganglion::test::count_or(300);
  for (std::uint64_t k = 0; k < count; ++k) {
    ganglion::Vector6d xi;
    for (int i = 0; i < 6; ++i) xi[i] = u(gen);
    const double s = (k % 3 == 0) ? 1e-6 : (k % 3 == 1 ? 1.0 : 1.7);
    xi *= s;
    const Eigen::Matrix4d expected = hat(xi).exp();
    const Eigen::Isometry3d T = ganglion::se3_exp(xi);
    CHECK((T.matrix() - expected).norm() < 1e-12);
    CHECK((ganglion::se3_log(T) - xi).norm() < 1e-10);
  }
}
