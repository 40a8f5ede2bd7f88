#pragma once
/// @file joint_inputs.hpp
/// What the joint-space controllers share: loading the robot model and the
/// gains at configure time, and, every tick, checking the measured state and
/// choosing the set-point (the reference, or the first measured position held
/// until a reference arrives, as controllers.pd does).

#include <limits>
#include <string>

#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Unbounded range end for ParamSpec.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Loads the `model` path parameter (URDF or DH yaml). Throws ConfigError
/// naming the parameter and the file if it cannot be loaded.
Model load_model_param(const Params& params, const std::string& name = "model");

/// A real-vector parameter with exactly `n` entries (one per joint of the
/// model `model_name`), as a JointVector. Throws ConfigError otherwise.
JointVector joint_gains(const Params& params, const std::string& name, int n,
                        const std::string& model_name);

/// The parameter spec of `model`, shared by every model-based component.
ParamSpec model_param_spec();

/// The set-point a joint controller tracks this tick, and the check of its
/// inputs. Real-time safe.
class JointSetpoint {
 public:
  /// Sizes the set-point for n joints (configure time).
  void resize(int n);
  /// Forgets the held position (on activate).
  void reset() { holding_ = false; }

  /// Reads `state` and `reference`. Returns false and calls owner.fault()
  /// if the state or the reference has the wrong size or a non-finite
  /// entry. On success, setpoint() is the reference (q, qdot, qddot,
  /// effort), or, until a reference has arrived, the first measured
  /// position with zero velocity, acceleration and effort.
  /// The caller must have checked state.has_value().
  bool read(Component& owner, const Input<JointState>& state,
            const Input<JointCommand>& reference) noexcept;

  /// The desired joint trajectory point of this tick (n).
  const JointCommand& setpoint() const { return setpoint_; }
  /// True while no reference has arrived and the first position is held.
  bool holding() const { return holding_; }

 private:
  JointCommand setpoint_;
  bool holding_ = false;
};

}  // namespace ganglion::components
