#pragma once
/// @file model_params.hpp
/// How a component gets its robot model and per-joint parameters: the
/// `model` path parameter (a URDF or a DH table in YAML, loaded once at
/// configure time) and real vectors checked against the model's joints.
///
///     model_ = load_model_param(params);          // in on_configure
///     data_.emplace(model_);                      // the workspace, sized once
///     kp_ = joint_vector_param(params, "kp", model_);
///     ...
///     out.tau = gravity(model_, *data_, s.q);     // in update(): no allocation

#include <string>
#include <vector>

#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"
#include "runtime/params.hpp"

namespace ganglion::components {

/// The spec of the `model` parameter (required), shared by every
/// model-based component.
param::Builder model_param();

/// Loads the path parameter `name` (URDF or DH yaml). Throws ConfigError
/// naming the parameter and the file if it cannot be loaded.
Model load_model_param(const Params& params, const std::string& name = "model");

/// Spec of the `frame` parameter (required): a frame of the model.
param::Builder frame_param();

/// The index of the model frame the `frame` parameter names; throws
/// ConfigError listing the model's frames if there is none of that name.
int frame_index_param(const Params& params, const Model& model);

/// The real-vector parameter `name` with exactly one entry per joint of
/// `model`, as a JointVector (nq). Throws ConfigError naming the parameter,
/// the model and both sizes otherwise.
JointVector joint_vector_param(const Params& params, const std::string& name, const Model& model);

/// The units and docs of a law's `kp` and `kd` gains (joint or task space).
struct GainDocs {
  const char* kp_unit;
  const char* kp_doc;
  const char* kd_unit;
  const char* kd_doc;
};

/// The specs of `kp` and `kd` (real vectors, each entry in [0, 1e9]).
std::vector<ParamSpec> gain_params(const GainDocs& gains);

/// The real-vector parameter `name` with 1..kMaxJoints entries (it sets the
/// number of joints n of a component without a model), as a JointVector.
JointVector joint_count_param(const Params& params, const std::string& name);

/// The real-vector parameter `name` with exactly n entries, as a JointVector
/// (Params::reals's message otherwise: "parameter 'kd' has 2 entries, expected 3").
JointVector joint_vector_param(const Params& params, const std::string& name, int n);

}  // namespace ganglion::components
