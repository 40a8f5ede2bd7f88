#pragma once
/// @file cubic_spline.hpp
/// Via-point splines for one axis: a C2 cubic spline through N knots
/// (natural or clamped ends), and a chain of quintic segments with chosen
/// via velocities and accelerations.

#include <vector>

#include "robotics/trajectory/quintic_polynomial.hpp"
#include "robotics/trajectory/scalar_sample.hpp"

namespace ganglion {

/// How the two free conditions of a C2 cubic spline are fixed.
enum class SplineEnd {
  kNatural,  ///< zero acceleration at the first and last knot
  kClamped,  ///< given velocity at the first and last knot
};

/// Cubic spline q(t) through knots (t_i, q_i), i = 0..n, with continuous
/// position, velocity and acceleration at every interior knot.
///
/// Chaining cubics with chosen via velocities leaves jumps in the
/// acceleration (Siciliano et al. 2009, ch. 4). Here the via velocities are not chosen: the
/// knot accelerations M_i are the unknowns. On segment i (length h_i) the
/// cubic with end accelerations M_i, M_{i+1} that interpolates q_i, q_{i+1} is
///   q(t) = M_i (t_{i+1} - t)^3 / (6 h_i) + M_{i+1} (t - t_i)^3 / (6 h_i)
///        + (q_i / h_i - M_i h_i / 6) (t_{i+1} - t)
///        + (q_{i+1} / h_i - M_{i+1} h_i / 6) (t - t_i),
/// and equal velocities at each interior knot give the tridiagonal rows
///   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
///       = 6 ((q_{i+1} - q_i) / h_i - (q_i - q_{i-1}) / h_{i-1}).
/// Natural ends set M_0 = M_n = 0; clamped ends add
///   2 h_0 M_0 + h_0 M_1 = 6 ((q_1 - q_0) / h_0 - v_0),
///   h_{n-1} M_{n-1} + 2 h_{n-1} M_n = 6 (v_n - (q_n - q_{n-1}) / h_{n-1}).
/// The system is strictly diagonally dominant, so the Thomas algorithm
/// (Gaussian elimination without pivoting) solves it in O(n).
class CubicSpline {
 public:
  /// Knot times (s, strictly increasing, at least 2) and positions (same
  /// count). For SplineEnd::kClamped, v_start and v_end are the end
  /// velocities; they are ignored for natural ends. Allocates; throws
  /// std::invalid_argument on bad input (configuration time).
  CubicSpline(std::vector<double> times, std::vector<double> positions,
              SplineEnd ends = SplineEnd::kNatural, double v_start = 0.0, double v_end = 0.0);

  /// State at time t (s), clamped to [t_0, t_n]. O(log n), never allocates.
  ScalarSample sample(double t) const;

  /// Knot accelerations M_i (n + 1), rad/s^2 or m/s^2.
  const std::vector<double>& knot_accelerations() const { return m_; }
  double start_time() const { return t_.front(); }  ///< s
  double end_time() const { return t_.back(); }     ///< s

 private:
  std::vector<double> t_;  // knot times (n + 1), s
  std::vector<double> q_;  // knot positions (n + 1)
  std::vector<double> m_;  // knot accelerations (n + 1)
};

/// A via point for QuinticSpline: time and full boundary state.
struct ViaPoint {
  double time = 0.0;    ///< s
  BoundaryState state;  ///< position, velocity and acceleration at `time`
};

/// Chain of quintic polynomials, one per pair of consecutive via points, each
/// meeting the chosen position, velocity and acceleration at both ends, so
/// the chain is C2 by construction.
class QuinticSpline {
 public:
  /// At least two via points with strictly increasing times. Allocates;
  /// throws std::invalid_argument on bad input.
  explicit QuinticSpline(const std::vector<ViaPoint>& points);

  /// State at time t (s), clamped to the first and last via time. Never allocates.
  ScalarSample sample(double t) const;

  double start_time() const { return segments_.front().t0(); }  ///< s
  double end_time() const { return segments_.back().tf(); }     ///< s

 private:
  std::vector<QuinticPolynomial> segments_;
};

}  // namespace ganglion
