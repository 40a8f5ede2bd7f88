#include "robotics/trajectory/cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ganglion {
namespace {

// Index i of the segment [t_i, t_{i+1}] holding t (t already clamped).
template <typename Times>
std::size_t segment_index(const Times& t, double x) {
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  std::size_t i = static_cast<std::size_t>(it - t.begin());
  i = i == 0 ? 0 : i - 1;
  return std::min(i, t.size() - 2);
}

}  // namespace

CubicSpline::CubicSpline(std::vector<double> times, std::vector<double> positions, SplineEnd ends,
                         double v_start, double v_end)
    : t_(std::move(times)), q_(std::move(positions)) {
  if (t_.size() < 2 || t_.size() != q_.size()) {
    throw std::invalid_argument(
        "CubicSpline: expected at least 2 knots and as many positions as "
        "times, found " +
        std::to_string(t_.size()) + " times and " + std::to_string(q_.size()) + " positions");
  }
  for (std::size_t i = 0; i < t_.size(); ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(q_[i])) {
      throw std::invalid_argument("CubicSpline: knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(t_[i] > t_[i - 1])) {
      throw std::invalid_argument("CubicSpline: knot times must increase strictly, knot " +
                                  std::to_string(i) + " does not");
    }
  }
  const std::size_t n = t_.size() - 1;  // number of segments
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = t_[i + 1] - t_[i];

  // Tridiagonal system lower[i] M_{i-1} + diag[i] M_i + upper[i] M_{i+1} = rhs[i].
  std::vector<double> lower(n + 1, 0.0), diag(n + 1, 1.0), upper(n + 1, 0.0), rhs(n + 1, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    lower[i] = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    upper[i] = h[i];
    rhs[i] = 6.0 * ((q_[i + 1] - q_[i]) / h[i] - (q_[i] - q_[i - 1]) / h[i - 1]);
  }
  if (ends == SplineEnd::kClamped) {
    diag[0] = 2.0 * h[0];
    upper[0] = h[0];
    rhs[0] = 6.0 * ((q_[1] - q_[0]) / h[0] - v_start);
    lower[n] = h[n - 1];
    diag[n] = 2.0 * h[n - 1];
    rhs[n] = 6.0 * (v_end - (q_[n] - q_[n - 1]) / h[n - 1]);
  }
  // Thomas algorithm: forward elimination, then back substitution.
  for (std::size_t i = 1; i <= n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m_.assign(n + 1, 0.0);
  m_[n] = rhs[n] / diag[n];
  for (std::size_t i = n; i-- > 0;) m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
}

ScalarSample CubicSpline::sample(double t) const {
  const double x = std::clamp(t, t_.front(), t_.back());
  const std::size_t i = segment_index(t_, x);
  const double h = t_[i + 1] - t_[i];
  const double a = t_[i + 1] - x;  // time to the segment's end
  const double b = x - t_[i];      // time since the segment's start
  const double mi = m_[i], mj = m_[i + 1];
  const double ci = q_[i] / h - mi * h / 6.0;
  const double cj = q_[i + 1] / h - mj * h / 6.0;
  ScalarSample out;
  out.position = (mi * a * a * a + mj * b * b * b) / (6.0 * h) + ci * a + cj * b;
  out.velocity = (-mi * a * a + mj * b * b) / (2.0 * h) - ci + cj;
  out.acceleration = (mi * a + mj * b) / h;
  out.jerk = (mj - mi) / h;
  return out;
}

QuinticSpline::QuinticSpline(const std::vector<ViaPoint>& points) {
  if (points.size() < 2) {
    throw std::invalid_argument("QuinticSpline: expected at least 2 via points, found " +
                                std::to_string(points.size()));
  }
  segments_.reserve(points.size() - 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    segments_.emplace_back(points[i].time, points[i + 1].time, points[i].state,
                           points[i + 1].state);
  }
}

ScalarSample QuinticSpline::sample(double t) const {
  const double x = std::clamp(t, start_time(), end_time());
  std::size_t lo = 0, hi = segments_.size() - 1;
  while (lo < hi) {  // first segment whose end time is >= x
    const std::size_t mid = (lo + hi) / 2;
    if (segments_[mid].tf() < x) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return segments_[lo].sample(x);
}

}  // namespace ganglion
