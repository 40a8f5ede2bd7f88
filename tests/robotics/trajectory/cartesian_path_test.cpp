// SE(3) paths: endpoints, the shortest arc, agreement with Eigen's own slerp,
// velocities against finite differences of the sampled poses, time scaling
// by a quintic, and the jerk-limited motion's limits and synchronisation.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "robotics/trajectory/cartesian_path.hpp"
#include "robotics/trajectory/quintic_polynomial.hpp"
#include "support/test_options.hpp"

using namespace ganglion;

namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

Pose random_pose(std::mt19937_64& rng) {
  Pose p;
  p.position = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  p.orientation = Eigen::Quaterniond(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                                     uniform(rng, -1, 1))
                      .normalized();
  return p;
}

// Rotation angle between two orientations (sign of the quaternion ignored).
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

}  // namespace

TEST_CASE("Cartesian path: endpoints, shortest arc, Eigen slerp, finite differences") {
  std::mt19937_64 rng(ganglion::test::options().seed + 30);
  const auto n = ganglion::test::count_or(2000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const CartesianPath path(a, b);
    const CartesianState s0 = path.at(0.0), s1 = path.at(1.0);
    CHECK((s0.pose.position - a.position).norm() < 1e-12);
    CHECK((s1.pose.position - b.position).norm() < 1e-12);
    CHECK(angle_between(s0.pose.orientation, a.orientation) < 1e-7);
    CHECK(angle_between(s1.pose.orientation, b.orientation) < 1e-7);
    CHECK(path.angle() <= M_PI + 1e-12);
    CHECK(std::abs(path.angle() - angle_between(a.orientation, b.orientation)) < 1e-7);
    const double s = uniform(rng, 0, 1);
    CHECK(angle_between(path.at(s).pose.orientation, a.orientation.slerp(s, b.orientation)) < 1e-7);
    // Finite differences in s: linear and angular velocity per unit sdot.
    const double h = 1e-6, sc = uniform(rng, 0.1, 0.9);
    const CartesianState m = path.at(sc - h), c = path.at(sc, 1.0, 0.0), p = path.at(sc + h);
    CHECK((c.velocity.linear - (p.pose.position - m.pose.position) / (2 * h)).norm() < 1e-8);
    const Eigen::Quaterniond dq = p.pose.orientation * m.pose.orientation.conjugate();
    const Eigen::AngleAxisd daa(dq);
    const Eigen::Vector3d omega_fd = daa.axis() * daa.angle() / (2 * h);
    CHECK((c.velocity.angular - omega_fd).norm() < 1e-6 * (1 + omega_fd.norm()));
  }
}

TEST_CASE("Cartesian path time-scaled by a quintic starts and ends at rest") {
  std::mt19937_64 rng(ganglion::test::options().seed + 31);
  const CartesianPath path(random_pose(rng), random_pose(rng));
  const QuinticPolynomial scaling(0.0, 2.0, {0, 0, 0}, {1, 0, 0});
  for (double t : {0.0, 2.0}) {
    const CartesianState s = sample(path, scaling, t);
    CHECK(s.velocity.linear.norm() < 1e-12);
    CHECK(s.velocity.angular.norm() < 1e-12);
    CHECK(s.linear_acceleration.norm() < 1e-12);
  }
  const CartesianState mid = sample(path, scaling, 1.0);
  CHECK((mid.pose.position - path.at(0.5).pose.position).norm() < 1e-12);
  CHECK(mid.velocity.linear.norm() == doctest::Approx(path.length() * 15.0 / 8.0 / 2.0));
}

TEST_CASE("jerk-limited Cartesian motion respects both sets of limits and ends on the pose") {
  std::mt19937_64 rng(ganglion::test::options().seed + 32);
  for (int k = 0; k < 300; ++k) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const CartesianPath path(a, b);
    CartesianLimits lim{uniform(rng, 0.1, 2), uniform(rng, 0.1, 5), uniform(rng, 0.1, 20),
                        uniform(rng, 0.1, 2), uniform(rng, 0.1, 5), uniform(rng, 0.1, 20)};
    JerkLimitedCartesianMotion motion;
    REQUIRE(motion.plan(path, lim) == Result::kWorking);
    const double T = motion.duration();
    for (int i = 0; i <= 2000; ++i) {
      const CartesianState s = motion.at(T * i / 2000.0);
      const double v = s.velocity.linear.norm(), w = s.velocity.angular.norm();
      CHECK(v <= lim.linear_velocity + 1e-9);
      CHECK(w <= lim.angular_velocity + 1e-9);
      CHECK(s.linear_acceleration.norm() <= lim.linear_acceleration + 1e-9);
      CHECK(s.angular_acceleration.norm() <= lim.angular_acceleration + 1e-9);
      // On the geometric path: orientation progress matches position progress.
      if (path.length() > 1e-6 && path.angle() > 1e-6) {
        const double sp = (s.pose.position - a.position).norm() / path.length();
        CHECK(angle_between(s.pose.orientation, path.at(sp).pose.orientation) < 1e-6);
      }
    }
    const CartesianState e = motion.at(T);
    CHECK((e.pose.position - b.position).norm() < 1e-8);
    CHECK(angle_between(e.pose.orientation, b.orientation) < 1e-7);
    CHECK(e.velocity.linear.norm() < 1e-8);
    CHECK(e.velocity.angular.norm() < 1e-8);
  }
}
