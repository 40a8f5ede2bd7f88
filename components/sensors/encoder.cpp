#include "sensors/encoder.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "runtime/errors.hpp"

namespace ganglion::components {

namespace {}  // namespace

std::vector<ParamSpec> Encoder::param_specs() {
  return {
      param::real_vector("resolution", {})
          .range(0.0, 1e9)
          .unit("rad or m")
          .doc("quantisation step per joint (0: none); empty: no quantisation"),
      param::real_vector("noise_stddev", {})
          .range(0.0, 1e9)
          .unit("rad or m")
          .doc(
              "standard deviation of the Gaussian position noise per joint (0: none); empty: none"),
      param::integer("seed", 0)
          .range(0.0, 9.2e18)
          .doc("seed of the noise generator (std::mt19937_64), re-applied at every activation"),
      param::boolean("pass_through", false)
          .doc("copy qdot and effort from the input (false: publish them as zero)"),
  };
}

void Encoder::on_configure(const Params& params) {
  const auto res = params.reals("resolution");
  const auto noise = params.reals("noise_stddev");
  if (!res.empty() && !noise.empty() && res.size() != noise.size()) {
    throw ConfigError("parameters 'resolution' (" + std::to_string(res.size()) +
                      " entries) and 'noise_stddev' (" + std::to_string(noise.size()) +
                      " entries) must have one entry per joint each, or be empty");
  }
  const std::size_t n = res.empty() ? noise.size() : res.size();
  if (n > static_cast<std::size_t>(kMaxJoints)) {
    throw ConfigError("at most " + std::to_string(kMaxJoints) + " joints, found " +
                      std::to_string(n));
  }
  n_ = static_cast<int>(n);
  resolution_.setZero(n_);
  noise_stddev_.setZero(n_);
  for (int i = 0; i < n_; ++i) {
    if (!res.empty()) resolution_[i] = res[static_cast<std::size_t>(i)];
    if (!noise.empty()) noise_stddev_[i] = noise[static_cast<std::size_t>(i)];
  }
  seed_ = static_cast<std::uint64_t>(params.integer("seed"));
  pass_through_ = params.boolean("pass_through");
}

void Encoder::on_activate() {
  rng_.seed(seed_);
  normal_.reset();
}

UpdateStatus Encoder::update(const Tick&) noexcept {
  if (!state.is_fresh()) return UpdateStatus::kOk;
  const JointState& in = state.value();
  const int n = in.size();
  if (n_ != 0 && n != n_) {
    fault("state has the wrong number of joints");
    return UpdateStatus::kFault;
  }
  if (!in.q.allFinite()) {
    fault("state q is not finite");
    return UpdateStatus::kFault;
  }
  JointState& out = measured.value();
  out.q.resize(n);
  for (int i = 0; i < n; ++i) {
    double y = in.q[i];
    if (n_ != 0) {
      if (noise_stddev_[i] > 0.0) y += noise_stddev_[i] * normal_(rng_);
      const double r = resolution_[i];
      if (r > 0.0) y = r * std::round(y / r);
    }
    out.q[i] = y;
  }
  if (pass_through_) {
    out.qdot = in.qdot;
    out.effort = in.effort;
  } else {
    out.qdot.setZero(n);
    out.effort.setZero(n);
  }
  measured.commit();
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
