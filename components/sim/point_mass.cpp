#include "sim/point_mass.hpp"

#include <cmath>

#include "runtime/errors.hpp"

namespace ganglion::components {

std::vector<ParamSpec> PointMass::param_specs() {
  return {
      param::real("mass", 1.0).range(1e-9, 1e9).unit("kg").doc("mass of each point"),
      param::real_vector("initial_position", {0.0})
          .range(-1e9, 1e9)
          .unit("m")
          .doc("initial positions; its length sets the number of masses n"),
      param::real_vector("initial_velocity", {})
          .range(-1e9, 1e9)
          .unit("m/s")
          .doc("initial velocities (n entries, or empty for zero)"),
  };
}

void PointMass::on_configure(const Params& params) {
  mass_ = params.real("mass");
  const auto x0 = params.reals("initial_position");
  if (x0.empty() || x0.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw ConfigError("parameter 'initial_position' must have 1.." + std::to_string(kMaxJoints) +
                      " entries, found " + std::to_string(x0.size()));
  }
  const int n = static_cast<int>(x0.size());
  auto v0 = params.reals("initial_velocity");
  if (v0.empty()) v0.assign(x0.size(), 0.0);
  if (v0.size() != x0.size()) {
    throw ConfigError("parameter 'initial_velocity' has " + std::to_string(v0.size()) +
                      " entries, expected " + std::to_string(n) + " (one per mass) or none");
  }
  x0_ = Eigen::Map<const Eigen::VectorXd>(x0.data(), n);
  v0_ = Eigen::Map<const Eigen::VectorXd>(v0.data(), n);
  now_.set_zero(n);
}

void PointMass::on_activate() {
  now_.q = x0_;
  now_.qdot = v0_;
  now_.effort.setZero();
}

UpdateStatus PointMass::update(const Tick&) noexcept {
  state.write(now_);
  return UpdateStatus::kOk;
}

void PointMass::advance(const Tick& tick) noexcept {
  if (!effort.has_value()) {
    now_.effort.setZero();
  } else {
    const JointVector& u = effort.value().tau;
    if (u.size() != now_.q.size()) {
      fault("effort has the wrong number of entries");
      return;
    }
    if (!u.allFinite()) {
      fault("effort is not finite");
      return;
    }
    now_.effort = u;
  }
  const double dt = tick.period();
  now_.qdot += (dt / mass_) * now_.effort;
  now_.q += dt * now_.qdot;
}

}  // namespace ganglion::components
