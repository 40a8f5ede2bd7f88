// Trapezoid and LSPB: boundary states, limits sampled densely, minimum time
// against an independent bisection on the reachable distance, the triangular
// case, and multi-axis synchronisation.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "robotics/trajectory/lspb.hpp"
#include "robotics/trajectory/trapezoidal_profile.hpp"
#include "support/test_options.hpp"

using namespace ganglion;

namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

// Largest rest-to-rest distance coverable in time T under vmax, amax, by the
// bang-coast-bang argument: accelerate for min(T/2, vmax/amax), coast, brake.
double max_distance(double T, double vmax, double amax) {
  const double ta = std::min(0.5 * T, vmax / amax);
  return amax * ta * ta + amax * ta * (T - 2 * ta);
}

// Minimum time by bisection on max_distance (independent of the closed form).
double bisect_min_time(double d, double vmax, double amax) {
  double lo = 0, hi = 1;
  while (max_distance(hi, vmax, amax) < d) hi *= 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (max_distance(mid, vmax, amax) < d ? lo : hi) = mid;
  }
  return hi;
}

void check_profile(const TrapezoidalProfile& p, double q0, double qf, double vmax, double amax) {
  const double T = p.duration();
  CHECK(std::abs(p.sample(0).position - q0) < 1e-10);
  CHECK(std::abs(p.sample(0).velocity) < 1e-10);
  CHECK(std::abs(p.sample(T).position - qf) < 1e-10);
  CHECK(std::abs(p.sample(T).velocity) < 1e-10);
  double prev = p.sample(0).position;
  for (int k = 1; k <= 1000; ++k) {
    const ScalarSample s = p.sample(T * k / 1000.0);
    CHECK(std::abs(s.velocity) <= vmax + 1e-9);
    CHECK(std::abs(s.acceleration) <= amax + 1e-9);
    CHECK(std::abs(s.position - prev) <= vmax * T / 1000.0 + 1e-9);
    prev = s.position;
  }
}

}  // namespace

TEST_CASE("trapezoid is minimum time and within limits, triangular when short") {
  std::mt19937_64 rng(ganglion::test::options().seed + 11);
  const auto n = ganglion::test::count_or(3000);
  int triangles = 0, trapezoids = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const double q0 = uniform(rng, -5, 5), qf = uniform(rng, -5, 5);
    const double vmax = uniform(rng, 0.1, 5), amax = uniform(rng, 0.1, 10);
    TrapezoidalProfile p(q0, qf, vmax, amax);
    const double expect = bisect_min_time(std::abs(qf - q0), vmax, amax);
    CHECK(std::abs(p.duration() - expect) < 1e-9 * (1 + expect));
    (p.triangular() ? triangles : trapezoids)++;
    if (k < 200) check_profile(p, q0, qf, vmax, amax);
  }
  CHECK(triangles > 0);
  CHECK(trapezoids > 0);
}

TEST_CASE("trapezoid stretched to a longer duration stays within limits") {
  TrapezoidalProfile p(1.0, -2.0, 1.5, 2.0, 7.0);
  CHECK(p.duration() == doctest::Approx(7.0));
  check_profile(p, 1.0, -2.0, 1.5, 2.0);
  CHECK_THROWS_AS(TrapezoidalProfile(0, 1, 1, 1, 0.5), std::invalid_argument);
}

TEST_CASE("LSPB follows Spong's blend formulas") {
  Lspb l(0.0, 4.0, 1.0, 5.0, 1.5);  // D = 4, T = 4, V in (1, 2]
  CHECK(l.blend_time() == doctest::Approx((1.5 * 4 - 4) / 1.5));
  CHECK(std::abs(l.sample(4.0).position - 5.0) < 1e-12);
  CHECK(std::abs(l.sample(2.0).velocity - 1.5) < 1e-12);
  CHECK(std::abs(l.sample(2.0).position - 3.0) < 1e-12);  // symmetric midpoint
  CHECK_THROWS_AS(Lspb(0.0, 4.0, 1.0, 5.0, 0.9), std::invalid_argument);
  CHECK_THROWS_AS(Lspb(0.0, 4.0, 1.0, 5.0, 2.1), std::invalid_argument);
  CHECK_THROWS_AS(Lspb(0.0, 4.0, 1.0, 5.0, -1.5), std::invalid_argument);
}

TEST_CASE("synchronized trapezoid: every axis ends together at the slowest axis' minimum time") {
  std::mt19937_64 rng(ganglion::test::options().seed + 12);
  for (int k = 0; k < 200; ++k) {
    const int n = 1 + static_cast<int>(rng() % 7);
    JointVector q0(n), qf(n), vmax(n), amax(n);
    double slowest = 0;
    for (int i = 0; i < n; ++i) {
      q0[i] = uniform(rng, -3, 3), qf[i] = uniform(rng, -3, 3);
      vmax[i] = uniform(rng, 0.2, 3), amax[i] = uniform(rng, 0.2, 6);
      slowest = std::max(slowest, bisect_min_time(std::abs(qf[i] - q0[i]), vmax[i], amax[i]));
    }
    SynchronizedTrapezoid s(q0, qf, vmax, amax);
    CHECK(std::abs(s.duration() - slowest) < 1e-9 * (1 + slowest));
    JointVector q, qd, qdd;
    s.sample(s.duration(), q, qd, qdd);
    CHECK((q - qf).cwiseAbs().maxCoeff() < 1e-10);
    CHECK(qd.cwiseAbs().maxCoeff() < 1e-10);
    for (int i = 0; i < n; ++i) {
      // Each axis is still moving until the common end, unless it stands still.
      if (std::abs(qf[i] - q0[i]) > 1e-6) {
        CHECK(std::abs(s.axis(i).sample(0.999 * s.duration()).velocity) > 0.0);
      }
      check_profile(s.axis(i), q0[i], qf[i], vmax[i], amax[i]);
    }
  }
}
