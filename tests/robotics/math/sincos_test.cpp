// The inline sincos against libm's sin and cos: random angles over the
// ranges joints use, quadrant boundaries, large and non-finite inputs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "robotics/math/sincos.hpp"
#include "support/test_options.hpp"

TEST_CASE("sincos matches std::sin / std::cos to a few ulp") {
  std::mt19937_64 gen(ganglion::test::options().seed + 21);
  const auto n = ganglion::test::count_or(200000);
  double worst = 0.0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const double range = (k % 3 == 0) ? 4.0 : (k % 3 == 1 ? 40.0 : 1e4);
    const double x = std::uniform_real_distribution<double>(-range, range)(gen);
    double s = 0.0, c = 0.0;
    ganglion::sincos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  MESSAGE("worst absolute error vs libm: ", worst);
  CHECK(worst < 4e-16);
  for (int q = -8; q <= 8; ++q) {
    for (double eps : {0.0, 1e-12, -1e-12}) {
      const double x = q * M_PI / 4 + eps;
      double s = 0.0, c = 0.0;
      ganglion::sincos(x, s, c);
      CHECK(std::abs(s - std::sin(x)) < 4e-16);
      CHECK(std::abs(c - std::cos(x)) < 4e-16);
    }
  }
  double s = 0.0, c = 0.0;
  ganglion::sincos(3e7, s, c);
  CHECK(s == std::sin(3e7));
  ganglion::sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
}
