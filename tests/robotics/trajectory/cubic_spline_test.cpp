// Via-point splines: interpolation, C2 continuity at every knot (left and
// right limits evaluated separately), end conditions, and the knot
// accelerations against an independent dense solve of all 4n coefficients.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "robotics/trajectory/cubic_spline.hpp"
#include "support/test_options.hpp"

using namespace ganglion;

namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

// Dense solve: segment i is c_i0 + c_i1 s + c_i2 s^2 + c_i3 s^3, s = t - t_i.
// Returns the acceleration 2 c_i2 at every knot (the last from segment n-1).
std::vector<double> dense_knot_accelerations(const std::vector<double>& t,
                                             const std::vector<double>& q, bool clamped, double v0,
                                             double vn) {
  const int n = static_cast<int>(t.size()) - 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4 * n, 4 * n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(4 * n);
  int r = 0;
  for (int i = 0; i < n; ++i) {
    const double h = t[i + 1] - t[i];
    A(r, 4 * i) = 1;
    b[r++] = q[i];
    A(r, 4 * i) = 1, A(r, 4 * i + 1) = h, A(r, 4 * i + 2) = h * h, A(r, 4 * i + 3) = h * h * h;
    b[r++] = q[i + 1];
    if (i + 1 < n) {  // velocity and acceleration continuity at knot i+1
      A(r, 4 * i + 1) = 1, A(r, 4 * i + 2) = 2 * h, A(r, 4 * i + 3) = 3 * h * h;
      A(r, 4 * (i + 1) + 1) = -1;
      ++r;
      A(r, 4 * i + 2) = 2, A(r, 4 * i + 3) = 6 * h;
      A(r, 4 * (i + 1) + 2) = -2;
      ++r;
    }
  }
  const double hl = t[n] - t[n - 1];
  if (clamped) {
    A(r, 1) = 1;
    b[r++] = v0;
    A(r, 4 * (n - 1) + 1) = 1, A(r, 4 * (n - 1) + 2) = 2 * hl, A(r, 4 * (n - 1) + 3) = 3 * hl * hl;
    b[r++] = vn;
  } else {
    A(r++, 2) = 2;
    A(r, 4 * (n - 1) + 2) = 2, A(r, 4 * (n - 1) + 3) = 6 * hl;
    ++r;
  }
  const Eigen::VectorXd c = A.fullPivLu().solve(b);
  std::vector<double> m(n + 1);
  for (int i = 0; i < n; ++i) m[i] = 2 * c[4 * i + 2];
  m[n] = 2 * c[4 * (n - 1) + 2] + 6 * c[4 * (n - 1) + 3] * hl;
  return m;
}

}  // namespace

TEST_CASE("cubic spline interpolates, is C2, and matches a dense solve") {
  std::mt19937_64 rng(ganglion::test::options().seed + 7);
  const auto cases = ganglion::test::count_or(300);
  for (std::uint64_t k = 0; k < cases; ++k) {
    const int knots = 2 + static_cast<int>(rng() % 12);
    std::vector<double> t(knots), q(knots);
    t[0] = uniform(rng, -1, 1);
    for (int i = 0; i < knots; ++i) {
      if (i > 0) t[i] = t[i - 1] + uniform(rng, 0.05, 2.0);
      q[i] = uniform(rng, -3, 3);
    }
    const bool clamped = (k % 2) == 1;
    const double v0 = uniform(rng, -2, 2), vn = uniform(rng, -2, 2);
    CubicSpline s(t, q, clamped ? SplineEnd::kClamped : SplineEnd::kNatural, v0, vn);
    const auto m = dense_knot_accelerations(t, q, clamped, v0, vn);
    for (int i = 0; i < knots; ++i) {
      CHECK(std::abs(s.sample(t[i]).position - q[i]) < 1e-10);
      CHECK(std::abs(s.knot_accelerations()[i] - m[i]) < 1e-7 * (1 + std::abs(m[i])));
    }
    for (int i = 1; i + 1 < knots; ++i) {
      const double e = 1e-9;
      const ScalarSample l = s.sample(t[i] - e), r = s.sample(t[i] + e);
      // Across 2e-9 s each quantity may move by its derivative times 2e-9.
      CHECK(std::abs(l.position - r.position) < 3e-9 * (1 + std::abs(l.velocity)));
      CHECK(std::abs(l.velocity - r.velocity) < 3e-9 * (1 + std::abs(l.acceleration)) + 1e-10);
      CHECK(std::abs(l.acceleration - r.acceleration) <
            3e-9 * (1 + std::abs(l.jerk) + std::abs(r.jerk)) + 1e-8);
    }
    if (clamped) {
      CHECK(std::abs(s.sample(t.front()).velocity - v0) < 1e-10);
      CHECK(std::abs(s.sample(t.back()).velocity - vn) < 1e-10);
    } else {
      CHECK(std::abs(s.sample(t.front()).acceleration) < 1e-10);
      CHECK(std::abs(s.sample(t.back()).acceleration) < 1e-10);
    }
  }
}

TEST_CASE("cubic spline reproduces a cubic exactly when clamped with its end velocities") {
  auto f = [](double x) { return 0.5 - x + 0.3 * x * x * x; };
  auto df = [](double x) { return -1 + 0.9 * x * x; };
  // A clamped spline is exact for cubics only if the cubic's acceleration is
  // consistent everywhere, which it is since the spline space contains it.
  std::vector<double> t{0, 0.4, 1.1, 1.5, 2.6}, q;
  for (double x : t) q.push_back(f(x));
  CubicSpline s(t, q, SplineEnd::kClamped, df(0), df(2.6));
  for (double x = 0; x <= 2.6; x += 0.01) CHECK(std::abs(s.sample(x).position - f(x)) < 1e-10);
}

TEST_CASE("quintic via-point spline meets every via state") {
  std::vector<ViaPoint> pts{
      {0.0, {0, 0, 0}}, {1.0, {1, 0.5, -0.2}}, {2.5, {0.2, -0.3, 0.1}}, {3.0, {0.5, 0, 0}}};
  QuinticSpline s(pts);
  for (const auto& p : pts) {
    const ScalarSample x = s.sample(p.time);
    CHECK(std::abs(x.position - p.state.position) < 1e-10);
    CHECK(std::abs(x.velocity - p.state.velocity) < 1e-10);
    CHECK(std::abs(x.acceleration - p.state.acceleration) < 1e-10);
  }
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const ScalarSample l = s.sample(pts[i].time - 1e-9), r = s.sample(pts[i].time + 1e-9);
    CHECK(std::abs(l.acceleration - r.acceleration) <
          3e-9 * (1 + std::abs(l.jerk) + std::abs(r.jerk)));
  }
  CHECK_THROWS_AS(CubicSpline({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  CHECK_THROWS_AS(QuinticSpline({pts[0]}), std::invalid_argument);
}
