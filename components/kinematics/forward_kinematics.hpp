#pragma once
/// @file forward_kinematics.hpp
/// kinematics.fk: the task-space state (pose and twist) of one frame of a
/// robot model, from the measured joint state.

#include <memory>
#include <string>
#include <vector>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_state.hpp"
#include "robotics/types/spatial.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Publishes, for the frame `frame` of the model `model`:
///   pose:  T_0f(q), the frame's position (m) and orientation in the base frame;
///   twist: J(q) qdot, with J the geometric Jacobian of the frame's origin in
///          base-frame axes: the linear velocity of the origin (m/s) and the
///          angular velocity (rad/s), both in the base frame.
/// Joint order is the model's. A state of the wrong size or a non-finite one
/// is a fault. A stale input is not recomputed (no output that tick).
class ForwardKinematics final : public Component {
 public:
  static constexpr const char* kType = "kinematics.fk";
  static constexpr const char* kDoc =
      "forward kinematics: pose and base-frame twist (J qdot) of one model frame";
  static std::vector<ParamSpec> param_specs();

  ForwardKinematics();
  ~ForwardKinematics() override;

  Input<JointState> state{this, "state", "measured joint state (n, model joint order)"};
  Output<Pose> pose{this, "pose", "pose of the frame in the base frame"};
  Output<Twist> twist{this, "twist",
                      "velocity of the frame origin and angular velocity, base frame"};

  /// The loaded model (valid after configure).
  const Model& model() const { return *model_; }
  /// Index of the published frame in the model (valid after configure).
  int frame() const { return frame_; }

 protected:
  void on_configure(const Params& params) override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  std::unique_ptr<Model> model_;
  std::unique_ptr<Data> data_;
  int frame_ = -1;
};

}  // namespace ganglion::components
