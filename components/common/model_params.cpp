#include "common/model_params.hpp"

#include <exception>

#include "robotics/model/model_file.hpp"
#include "runtime/errors.hpp"

namespace ganglion::components {

param::Builder model_param() {
  return param::path("model").doc(
      "robot model file (.urdf or DH .yaml); its joint order is the ports' order");
}

param::Builder frame_param() {
  return param::string("frame").doc("controlled frame of the model (e.g. the Panda's 'flange')");
}

int frame_index_param(const Params& params, const Model& model) {
  const std::string& name = params.string("frame");
  const int id = model.find_frame(name);
  if (id < 0) {
    std::string names;
    for (const Frame& f : model.frames) names += (names.empty() ? "" : ", ") + f.name;
    throw ConfigError("parameter 'frame': the model '" + model.name + "' has no frame '" + name +
                      "' (its frames: " + names + ")");
  }
  return id;
}

std::vector<ParamSpec> gain_params(const GainDocs& gains) {
  return {param::real_vector("kp").range(0.0, 1e9).unit(gains.kp_unit).doc(gains.kp_doc),
          param::real_vector("kd").range(0.0, 1e9).unit(gains.kd_unit).doc(gains.kd_doc)};
}

Model load_model_param(const Params& params, const std::string& name) {
  const std::string& path = params.path(name);
  try {
    return load_model_file(path);
  } catch (const std::exception& e) {
    throw ConfigError("parameter '" + name + "': cannot load the robot model '" + path +
                      "': " + e.what());
  }
}

namespace {

JointVector to_joint_vector(const std::vector<double>& values) {
  JointVector v(static_cast<int>(values.size()));
  for (int i = 0; i < v.size(); ++i) v[i] = values[static_cast<std::size_t>(i)];
  return v;
}

}  // namespace

JointVector joint_vector_param(const Params& params, const std::string& name, int n) {
  return to_joint_vector(params.reals(name, static_cast<std::size_t>(n)));
}

JointVector joint_vector_param(const Params& params, const std::string& name, const Model& model) {
  const auto values = params.reals(name);
  if (static_cast<int>(values.size()) != model.nq()) {
    throw ConfigError("parameter '" + name + "' has " + std::to_string(values.size()) +
                      " entries, the model '" + model.name + "' has " + std::to_string(model.nq()) +
                      " joints");
  }
  return to_joint_vector(values);
}

JointVector joint_count_param(const Params& params, const std::string& name) {
  const auto values = params.reals(name);
  if (values.empty() || values.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw ConfigError("parameter '" + name + "' must have 1.." + std::to_string(kMaxJoints) +
                      " entries, found " + std::to_string(values.size()));
  }
  return to_joint_vector(values);
}

}  // namespace ganglion::components
