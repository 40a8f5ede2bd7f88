#pragma once
/// @file sincos.hpp
/// sin and cos of one angle together, inline, for the kinematics hot loops.
///
/// Forward kinematics spends most of its time in libm's sin and cos (about
/// 12-17 ns per pair here). This version is branch-light and inlinable:
///  1. Cody-Waite reduction: n = round(x 2/pi), r = x - n (pi/2)_hi - n (pi/2)_lo,
///     with (pi/2)_hi holding 31 significant bits so n (pi/2)_hi is exact for |n| < 2^22;
///     r lies in [-pi/4, pi/4].
///  2. Taylor polynomials on [-pi/4, pi/4], evaluated by Estrin's scheme:
///     sin to x^15, cos to x^16; the first omitted terms are below
///     (pi/4)^17/17! ~ 4.6e-17 and (pi/4)^18/18! ~ 2e-18.
///  3. Quadrant n mod 4 rotates (sin r, cos r).
/// Accurate to a few ulp for |x| < 1e5 rad; beyond that it falls back to libm.
/// Tested against std::sin / std::cos in tests/robotics/math/sincos_test.cpp.

#include <cmath>

namespace ganglion {

/// Sets s = sin(x), c = cos(x); x in rad.
inline void sincos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {  // also catches NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.5707963267341256;     // pi/2 to 31 significant bits
  constexpr double kPio2Lo = 6.077100506506192e-11;  // pi/2 - kPio2Hi
  constexpr double kRound = 6755399441055744.0;      // 1.5 * 2^52: adding it rounds to an integer
  const double n = (x * kTwoOverPi + kRound) - kRound;
  const double r = (x - n * kPio2Hi) - n * kPio2Lo;
  const double z = r * r;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  // Estrin's scheme (shorter dependency chains than Horner):
  // sin r = r (1 - z/3! + z^2/5! - ... - z^7/15!)
  const double s01 = 1.0 - z * (1.0 / 6);
  const double s23 = 1.0 / 120 - z * (1.0 / 5040);
  const double s45 = 1.0 / 362880 - z * (1.0 / 39916800);
  const double s67 = 1.0 / 6227020800.0 - z * (1.0 / 1307674368000.0);
  const double ps = (s01 + z2 * s23) + z4 * (s45 + z2 * s67);
  // cos r = 1 - z/2! + z^2/4! - ... + z^8/16!
  const double c01 = 1.0 - z * 0.5;
  const double c23 = 1.0 / 24 - z * (1.0 / 720);
  const double c45 = 1.0 / 40320 - z * (1.0 / 3628800);
  const double c67 = 1.0 / 479001600.0 - z * (1.0 / 87178291200.0);
  const double c8 = 1.0 / 20922789888000.0;
  const double pc = (c01 + z2 * c23) + z4 * ((c45 + z2 * c67) + z4 * c8);
  const double sr = r * ps;
  const double cr = pc;
  // Quadrant n mod 4: (s, c) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr).
  const long quadrant = static_cast<long>(n) & 3;
  const bool odd = (quadrant & 1) != 0;
  const double s_abs = odd ? cr : sr;
  const double c_abs = odd ? sr : cr;
  s = (quadrant & 2) != 0 ? -s_abs : s_abs;
  c = (quadrant == 1 || quadrant == 2) ? -c_abs : c_abs;
}

}  // namespace ganglion
