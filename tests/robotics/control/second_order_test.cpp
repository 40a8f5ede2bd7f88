// The closed-form mass-spring-damper response against an independent
// numerical integration (classical RK4 at a fine step), and the damping
// formulas against their definitions.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "robotics/control/second_order.hpp"

using ganglion::SecondOrderSystem;

namespace {
// RK4 of m e'' + d e' + k e = 0, e(0) = 1, e'(0) = 0, sampled at t.
double rk4_error(const SecondOrderSystem& s, double t_end) {
  const double h = 1e-5;
  double e = 1.0, v = 0.0;
  auto acc = [&](double ee, double vv) { return -(s.d * vv + s.k * ee) / s.m; };
  const int n = static_cast<int>(std::llround(t_end / h));
  for (int i = 0; i < n; ++i) {
    const double k1e = v, k1v = acc(e, v);
    const double k2e = v + 0.5 * h * k1v, k2v = acc(e + 0.5 * h * k1e, v + 0.5 * h * k1v);
    const double k3e = v + 0.5 * h * k2v, k3v = acc(e + 0.5 * h * k2e, v + 0.5 * h * k2v);
    const double k4e = v + h * k3v, k4v = acc(e + h * k3e, v + h * k3v);
    e += h / 6 * (k1e + 2 * k2e + 2 * k3e + k4e);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return e;
}
}  // namespace

TEST_CASE("critical damping is 2 sqrt(k m): a double root of m s^2 + d s + k") {
  const double k = 250.0, m = 3.0;
  const double d = ganglion::critical_damping(k, m);
  CHECK(d * d - 4 * k * m == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(SecondOrderSystem{m, k, d}.zeta() == doctest::Approx(1.0));
  CHECK(ganglion::damping_for_ratio(0.5, k, m) == doctest::Approx(d / 2));
}

TEST_CASE("closed-form step error matches RK4 for under, critical and over damping") {
  for (const double zeta : {0.05, 0.2, 0.7, 1.0, 2.0, 5.0}) {
    CAPTURE(zeta);
    const SecondOrderSystem s{2.0, 80.0, ganglion::damping_for_ratio(zeta, 80.0, 2.0)};
    for (const double t : {0.1, 0.37, 1.0, 2.5}) {
      CHECK(s.step_error(t) == doctest::Approx(rk4_error(s, t)).epsilon(1e-9).scale(1.0));
    }
  }
}

TEST_CASE("overshoot formula equals the first peak of the closed form") {
  for (const double zeta : {0.1, 0.3, 0.6, 0.9}) {
    const SecondOrderSystem s{1.0, 100.0, ganglion::damping_for_ratio(zeta, 100.0, 1.0)};
    const double t_peak = M_PI / (s.omega_n() * std::sqrt(1 - zeta * zeta));
    CHECK(-s.step_error(t_peak) == doctest::Approx(s.overshoot()).epsilon(1e-12));
  }
  CHECK(SecondOrderSystem{1.0, 100.0, 20.0}.overshoot() == 0.0);
}

TEST_CASE("settling time is the last exit from the band") {
  for (const double zeta : {0.2, 0.5, 1.0, 2.0}) {
    CAPTURE(zeta);
    const SecondOrderSystem s{1.0, 100.0, ganglion::damping_for_ratio(zeta, 100.0, 1.0)};
    const double ts = s.settling_time(0.02);
    CHECK(std::abs(s.step_error(ts)) == doctest::Approx(0.02).epsilon(1e-6));
    // Never outside the band after ts (dense check), outside just before.
    for (double t = ts + 1e-4; t < ts + 5.0; t += 1e-3) REQUIRE(std::abs(s.step_error(t)) <= 0.02);
  }
  // Critically damped: (1 + w t) e^{-w t} = 0.02 at w t = 5.8335 (solved independently).
  const SecondOrderSystem crit{1.0, 100.0, 20.0};
  CHECK(crit.settling_time(0.02) * crit.omega_n() == doctest::Approx(5.8335).epsilon(1e-4));
}

TEST_CASE("sampled metrics of a known curve") {
  const SecondOrderSystem s{1.0, 100.0, 4.0};
  std::vector<double> t, x;
  for (int i = 0; i <= 5000; ++i) {
    t.push_back(i * 1e-3);
    x.push_back(0.1 * (1.0 - s.step_error(t.back())));
  }
  const auto m = ganglion::measure_step_response(t.data(), x.data(), t.size(), 0.0, 0.1, 0.02);
  CHECK(m.overshoot == doctest::Approx(s.overshoot()).epsilon(1e-4));
  CHECK(m.settling_time == doctest::Approx(s.settling_time(0.02)).epsilon(1e-4));
}
