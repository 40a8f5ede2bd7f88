#pragma once
/// @file robotics_test_util.hpp
/// Helpers shared by the robotics suites: shipped model paths, seeded random
/// joint vectors within limits, matrix comparison.

#include <cmath>
#include <random>
#include <string>

#include "robotics/model/dh_loader.hpp"
#include "robotics/model/model.hpp"
#include "robotics/model/model_file.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "support/test_options.hpp"

namespace ganglion::test {

/// Path of a file under configs/models/.
inline std::string model_path(const std::string& relative) {
  return std::string(GANGLION_MODELS_DIR) + "/" + relative;
}

/// Loads a shipped model by its path under configs/models/ (.urdf or DH .yaml).
inline Model load_model(const std::string& relative) {
  return load_model_file(model_path(relative));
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

/// A small tree with every joint kind and general axes, where a prismatic
/// joint's axis is not parallel to the angular velocity carrying it (the
/// shipped RRP and SCARA have all axes parallel, which hides Coriolis terms):
///   base -> R(z) -> P(x) -> R(general) -> P(general)   and   R(z) -> R(y) -> R(x) (a branch).
inline Model mixed_test_model() {
  Model m;
  m.name = "mixed";
  auto joint = [](const char* name, JointType type, int parent, Eigen::Vector3d axis,
                  Eigen::Vector3d offset, double rx) {
    Joint j;
    j.name = name;
    j.type = type;
    j.parent = parent;
    j.axis = axis.normalized();
    j.placement = Eigen::Translation3d(offset) * Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX());
    j.limits.position_min = -1.5;
    j.limits.position_max = 1.5;
    return j;
  };
  m.add_joint(joint("r1", JointType::kRevolute, -1, {0, 0, 1}, {0, 0, 0.3}, 0.0), {}, "b1");
  m.add_joint(joint("p2", JointType::kPrismatic, 0, {1, 0, 0}, {0.1, 0.2, 0}, 0.4), {}, "b2");
  m.add_joint(joint("r3", JointType::kRevolute, 1, {1, 2, 3}, {0, 0, 0.25}, -0.7), {}, "b3");
  m.add_joint(joint("p4", JointType::kPrismatic, 2, {0, 1, 1}, {0.2, 0, 0}, 1.1), {}, "b4");
  m.add_joint(joint("r5", JointType::kRevolute, 0, {0, 1, 0}, {0, 0.3, 0.1}, 0.0), {}, "b5");
  m.add_joint(joint("r6", JointType::kRevolute, 4, {1, 0, 0}, {0.1, 0, 0.1}, 0.2), {}, "b6");
  Frame tool;
  tool.name = "tool";
  tool.body = 3;
  tool.placement =
      Eigen::Translation3d(0.05, -0.02, 0.1) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  m.add_frame(tool);
  return m;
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
