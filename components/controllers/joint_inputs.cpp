#include "controllers/joint_inputs.hpp"

#include <exception>
#include <limits>

#include "robotics/model/model_file.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

Model load_model_param(const Params& params, const std::string& name) {
  const std::string& path = params.path(name);
  try {
    return load_model_file(path);
  } catch (const std::exception& e) {
    throw ConfigError("parameter '" + name + "': cannot load the robot model '" + path +
                      "': " + e.what());
  }
}

JointVector joint_gains(const Params& params, const std::string& name, int n,
                        const std::string& model_name) {
  const auto values = params.reals(name);
  if (static_cast<int>(values.size()) != n) {
    throw ConfigError("parameter '" + name + "' has " + std::to_string(values.size()) +
                      " entries, the model '" + model_name + "' has " + std::to_string(n) +
                      " joints");
  }
  JointVector v(n);
  for (int i = 0; i < n; ++i) v[i] = values[static_cast<std::size_t>(i)];
  return v;
}

ParamSpec model_param_spec() {
  return {"model",
          ParamType::path,
          std::nullopt,
          -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity(),
          "",
          "robot model file (.urdf or DH .yaml); its joint order is the ports' order"};
}

void JointSetpoint::resize(int n) {
  setpoint_.set_zero(n);
  holding_ = false;
}

bool JointSetpoint::read(Component& owner, const Input<JointState>& state,
                         const Input<JointCommand>& reference) noexcept {
  const int n = setpoint_.size();
  const JointState& s = state.value();
  if (s.size() != n || s.qdot.size() != n) {
    owner.fault("state has the wrong number of joints");
    return false;
  }
  if (!s.q.allFinite() || !s.qdot.allFinite()) {
    owner.fault("state is not finite");
    return false;
  }
  if (reference.has_value()) {
    const JointCommand& r = reference.value();
    if (r.size() != n || r.qdot.size() != n || r.qddot.size() != n || r.effort.size() != n) {
      owner.fault("reference has the wrong number of joints");
      return false;
    }
    if (!r.q.allFinite() || !r.qdot.allFinite() || !r.qddot.allFinite() || !r.effort.allFinite()) {
      owner.fault("reference is not finite");
      return false;
    }
    setpoint_ = r;
    holding_ = false;
    return true;
  }
  if (!holding_) {
    setpoint_.set_zero(n);
    setpoint_.q = s.q;
    holding_ = true;
  }
  return true;
}

}  // namespace ganglion::components
