// Cubic and quintic polynomials against the boundary systems of Spong et al. 2006 solved
// independently (dense LU of the absolute-time matrix), and against finite
// differences of their own position for the derivatives.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "robotics/trajectory/cubic_polynomial.hpp"
#include "robotics/trajectory/quintic_polynomial.hpp"
#include "support/test_options.hpp"

using namespace ganglion;

namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

// Row of derivative order k of the monomial basis 1, t, ..., t^(m-1) at t.
Eigen::VectorXd monomial_row(int m, int k, double t) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(m);
  for (int p = k; p < m; ++p) {
    double c = 1.0;
    for (int q = 0; q < k; ++q) c *= (p - q);
    r[p] = c * std::pow(t, p - k);
  }
  return r;
}

double eval(const Eigen::VectorXd& a, int k, double t) {
  return monomial_row(static_cast<int>(a.size()), k, t).dot(a);
}

}  // namespace

TEST_CASE("cubic polynomial meets its boundary conditions and matches the textbook 4x4 system") {
  std::mt19937_64 rng(ganglion::test::options().seed);
  const auto n = ganglion::test::count_or(2000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const double t0 = uniform(rng, -3, 3), tf = t0 + uniform(rng, 0.1, 4);
    const double q0 = uniform(rng, -2, 2), v0 = uniform(rng, -2, 2);
    const double qf = uniform(rng, -2, 2), vf = uniform(rng, -2, 2);
    CubicPolynomial c(t0, tf, q0, v0, qf, vf);
    CHECK(std::abs(c.sample(t0).position - q0) < 1e-10);
    CHECK(std::abs(c.sample(t0).velocity - v0) < 1e-10);
    CHECK(std::abs(c.sample(tf).position - qf) < 1e-10);
    CHECK(std::abs(c.sample(tf).velocity - vf) < 1e-10);

    Eigen::Matrix4d A;
    A.row(0) = monomial_row(4, 0, t0);
    A.row(1) = monomial_row(4, 1, t0);
    A.row(2) = monomial_row(4, 0, tf);
    A.row(3) = monomial_row(4, 1, tf);
    const Eigen::VectorXd a = A.fullPivLu().solve(Eigen::Vector4d(q0, v0, qf, vf));
    const double t = uniform(rng, t0, tf);
    const ScalarSample s = c.sample(t);
    CHECK(std::abs(s.position - eval(a, 0, t)) < 1e-8);
    CHECK(std::abs(s.velocity - eval(a, 1, t)) < 1e-8);
    CHECK(std::abs(s.acceleration - eval(a, 2, t)) < 1e-7);
    CHECK(std::abs(s.jerk - eval(a, 3, t)) < 1e-6);
  }
}

TEST_CASE("quintic polynomial meets its boundary conditions and matches the textbook 6x6 system") {
  std::mt19937_64 rng(ganglion::test::options().seed + 1);
  const auto n = ganglion::test::count_or(2000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const double t0 = uniform(rng, -3, 3), tf = t0 + uniform(rng, 0.2, 4);
    BoundaryState s0{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)};
    BoundaryState sf{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)};
    QuinticPolynomial p(t0, tf, s0, sf);
    CHECK(std::abs(p.sample(t0).position - s0.position) < 1e-10);
    CHECK(std::abs(p.sample(t0).velocity - s0.velocity) < 1e-10);
    CHECK(std::abs(p.sample(t0).acceleration - s0.acceleration) < 1e-10);
    CHECK(std::abs(p.sample(tf).position - sf.position) < 1e-10);
    CHECK(std::abs(p.sample(tf).velocity - sf.velocity) < 1e-10);
    CHECK(std::abs(p.sample(tf).acceleration - sf.acceleration) < 1e-10);

    Eigen::Matrix<double, 6, 6> A;
    for (int r = 0; r < 3; ++r) {
      A.row(r) = monomial_row(6, r, t0);
      A.row(r + 3) = monomial_row(6, r, tf);
    }
    Eigen::Matrix<double, 6, 1> b;
    b << s0.position, s0.velocity, s0.acceleration, sf.position, sf.velocity, sf.acceleration;
    const Eigen::VectorXd a = A.fullPivLu().solve(b);
    const double t = uniform(rng, t0, tf);
    const ScalarSample s = p.sample(t);
    CHECK(std::abs(s.position - eval(a, 0, t)) < 1e-7);
    CHECK(std::abs(s.velocity - eval(a, 1, t)) < 1e-7);
    CHECK(std::abs(s.acceleration - eval(a, 2, t)) < 1e-6);
    CHECK(std::abs(s.jerk - eval(a, 3, t)) < 1e-7 * (1 + std::abs(s.jerk)) + 1e-5);
  }
}

TEST_CASE("polynomial derivatives agree with central differences") {
  QuinticPolynomial p(1.0, 3.0, {0.3, -0.2, 0.5}, {1.7, 0.4, -0.8});
  CubicPolynomial c(1.0, 3.0, 0.3, -0.2, 1.7, 0.4);
  const double h = 1e-5;
  for (double t = 1.1; t < 2.95; t += 0.1) {
    CHECK(std::abs((p.sample(t + h).position - p.sample(t - h).position) / (2 * h) -
                   p.sample(t).velocity) < 1e-8);
    CHECK(std::abs((p.sample(t + h).velocity - p.sample(t - h).velocity) / (2 * h) -
                   p.sample(t).acceleration) < 1e-8);
    CHECK(std::abs((p.sample(t + h).acceleration - p.sample(t - h).acceleration) / (2 * h) -
                   p.sample(t).jerk) < 1e-7);
    CHECK(std::abs((c.sample(t + h).position - c.sample(t - h).position) / (2 * h) -
                   c.sample(t).velocity) < 1e-8);
    CHECK(std::abs((c.sample(t + h).velocity - c.sample(t - h).velocity) / (2 * h) -
                   c.sample(t).acceleration) < 1e-8);
  }
}

TEST_CASE("polynomials reject an empty interval") {
  CHECK_THROWS_AS(CubicPolynomial(1.0, 1.0, 0, 0, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(QuinticPolynomial(2.0, 1.0, {}, {}), std::invalid_argument);
}
