// Euler angles, rate maps and orientation errors against independent
// constructions: Eigen's AngleAxis products, finite differences of R(t),
// and round trips including the singular and near-180-degree cases.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "robotics/math/lie.hpp"
#include "robotics/math/orientation.hpp"
#include "support/test_options.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::mt19937_64 make_rng(std::uint64_t salt) {
  return std::mt19937_64(ganglion::test::options().seed + salt);
}

Matrix3d random_rotation(std::mt19937_64& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(gen), n(gen), n(gen), n(gen));
  return q.normalized().toRotationMatrix();
}

Vector3d random_unit(std::mt19937_64& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vector3d(n(gen), n(gen), n(gen)).normalized();
}

// Angular velocity (world) of R(t) by central differences: [w]x = dR/dt R^T.
Vector3d fd_omega(const auto& R_of_t, double h = 1e-6) {
  const Matrix3d dR = (R_of_t(h) - R_of_t(-h)) / (2.0 * h);
  const Matrix3d W = dR * R_of_t(0.0).transpose();
  return Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2.0;
}

}  // namespace

TEST_CASE("rpy: definition, round trips, gimbal lock") {
  auto gen = make_rng(1);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  std::uniform_real_distribution<double> up(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  const auto n = ganglion::test::count_or(1000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const Vector3d rpy(u(gen), up(gen), u(gen));
    const Matrix3d R = ganglion::rotation_from_rpy(rpy);
    const Matrix3d expected = (Eigen::AngleAxisd(rpy[2], Vector3d::UnitZ()).toRotationMatrix() *
                               Eigen::AngleAxisd(rpy[1], Vector3d::UnitY()).toRotationMatrix() *
                               Eigen::AngleAxisd(rpy[0], Vector3d::UnitX()).toRotationMatrix());
    CHECK((R - expected).norm() < 1e-14);
    CHECK((ganglion::rpy_from_rotation(R) - rpy).norm() < 1e-9);
    const Matrix3d Rr = random_rotation(gen);
    CHECK((ganglion::rotation_from_rpy(ganglion::rpy_from_rotation(Rr)) - Rr).norm() < 1e-12);
  }
  for (double pitch : {M_PI / 2, -M_PI / 2}) {
    const Matrix3d R = ganglion::rotation_from_rpy(Vector3d(0.3, pitch, -1.1));
    const Vector3d rpy = ganglion::rpy_from_rotation(R);
    CHECK(rpy[2] == 0.0);
    CHECK((ganglion::rotation_from_rpy(rpy) - R).norm() < 1e-12);
  }
}

TEST_CASE("zyz: round trips incl. theta = 0 and pi") {
  auto gen = make_rng(2);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  std::uniform_real_distribution<double> ut(1e-3, M_PI - 1e-3);
  const auto n = ganglion::test::count_or(1000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const Vector3d zyz(u(gen), ut(gen), u(gen));
    const Matrix3d R = ganglion::rotation_from_zyz(zyz);
    CHECK((ganglion::zyz_from_rotation(R) - zyz).norm() < 1e-9);
    const Matrix3d Rr = random_rotation(gen);
    CHECK((ganglion::rotation_from_zyz(ganglion::zyz_from_rotation(Rr)) - Rr).norm() < 1e-12);
  }
  for (double theta : {0.0, M_PI}) {
    const Matrix3d R = ganglion::rotation_from_zyz(Vector3d(0.7, theta, 0.4));
    CHECK((ganglion::rotation_from_zyz(ganglion::zyz_from_rotation(R)) - R).norm() < 1e-12);
  }
}

TEST_CASE("rate maps T(phi) equal finite differences of R(phi(t))") {
  auto gen = make_rng(3);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int k = 0; k < 100; ++k) {
    const Vector3d phi(u(gen), u(gen) * 0.9 + (k % 2 ? 0.0 : 1.6), u(gen));
    const Vector3d phidot(u(gen), u(gen), u(gen));
    const Vector3d w_rpy =
        fd_omega([&](double t) { return ganglion::rotation_from_rpy(phi + t * phidot); });
    CHECK((ganglion::rpy_rate_map(phi) * phidot - w_rpy).norm() < 1e-8);
    const Vector3d w_zyz =
        fd_omega([&](double t) { return ganglion::rotation_from_zyz(phi + t * phidot); });
    CHECK((ganglion::zyz_rate_map(phi) * phidot - w_zyz).norm() < 1e-8);
  }
}

TEST_CASE("quaternion <-> matrix round trips, near 0 and near 180 degrees") {
  auto gen = make_rng(4);
  const auto n = ganglion::test::count_or(1000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const Matrix3d R = random_rotation(gen);
    const Eigen::Quaterniond q = ganglion::quaternion_from_rotation(R);
    CHECK(q.w() >= 0.0);
    CHECK(std::abs(q.norm() - 1.0) < 1e-14);
    CHECK((q.toRotationMatrix() - R).norm() < 1e-14);
  }
  for (double angle : {0.0, 1e-12, 1e-7, 1e-3, M_PI - 1e-3, M_PI - 1e-7, M_PI - 1e-10, M_PI}) {
    for (int k = 0; k < 20; ++k) {
      const Vector3d axis = random_unit(gen);
      const Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const Eigen::Quaterniond q = ganglion::quaternion_from_rotation(R);
      CHECK((q.toRotationMatrix() - R).norm() < 1e-14);
      // log: the same rotation back, and the axis-angle itself away from the sign flip at pi.
      const Vector3d w = ganglion::so3_log(R);
      CHECK(w.norm() <= M_PI + 1e-12);
      CHECK((ganglion::so3_exp(w) - R).norm() < 1e-13);
      if (angle < M_PI - 1e-9)
        CHECK((w - angle * axis).norm() < 1e-9);
      else
        CHECK(std::min((w - angle * axis).norm(), (w + angle * axis).norm()) < 1e-7);
    }
  }
}

TEST_CASE("orientation errors") {
  auto gen = make_rng(5);
  for (int k = 0; k < 200; ++k) {
    const Matrix3d R = random_rotation(gen);
    const Matrix3d Rd = random_rotation(gen);
    const Vector3d e = ganglion::orientation_error(Rd, R);
    CHECK((ganglion::so3_exp(e) * R - Rd).norm() < 1e-12);
    // Quaternion error = sin(t/2) u for the same error rotation.
    const Eigen::Quaterniond q(R), qd(Rd);
    const Vector3d eq = ganglion::quaternion_error(qd, q);
    const double t = e.norm();
    CHECK((eq - std::sin(t / 2.0) * e / t).norm() < 1e-12);
  }
  CHECK(ganglion::orientation_error(Matrix3d::Identity(), Matrix3d::Identity()).norm() == 0.0);
}
