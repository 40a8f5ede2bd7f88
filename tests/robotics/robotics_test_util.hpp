#pragma once
/// @file robotics_test_util.hpp
/// Helpers shared by the robotics suites: shipped model paths, seeded random
/// joint vectors within limits, matrix comparison.

#include <cmath>
#include <random>
#include <string>

#include "robotics/model/model.hpp"
#include "support/test_options.hpp"

namespace ganglion::test {

/// Path of a file under configs/models/.
inline std::string model_path(const std::string& relative) {
  return std::string(GANGLION_MODELS_DIR) + "/" + relative;
}

/// A generator seeded from --seed and a per-test salt, so tests are independent.
inline std::mt19937_64 rng(std::uint64_t salt) {
  return std::mt19937_64(options().seed ^ (salt * 0x9E3779B97F4A7C15ull));
}

/// Uniform random q within the position limits, shrunk by `margin` (rad or m)
/// on each side; unbounded joints use [-pi, pi].
inline JointVector random_q(const Model& model, std::mt19937_64& gen, double margin = 0.0) {
  JointVector q(model.nq());
  for (int i = 0; i < model.nq(); ++i) {
    const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
    double lo = std::isfinite(l.position_min) ? l.position_min + margin : -M_PI;
    double hi = std::isfinite(l.position_max) ? l.position_max - margin : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(gen);
  }
  return q;
}

/// Uniform random vector in [-scale, scale]^n.
inline JointVector random_vector(int n, std::mt19937_64& gen, double scale = 1.0) {
  JointVector v(n);
  std::uniform_real_distribution<double> u(-scale, scale);
  for (int i = 0; i < n; ++i) v[i] = u(gen);
  return v;
}

/// Largest absolute entry of a - b.
template <class A, class B>
double max_abs_diff(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace ganglion::test
