#pragma once
/// @file task_controller.hpp
/// The skeleton every operational-space controller shares: its ports, the
/// model, frame, task and task-space gains, and the state and effort checks.
/// A controller writes its kinematics and its law in control(): it computes
/// the frame's pose, calls read_setpoint(pose), and writes tau.

#include <optional>
#include <vector>

#include "common/task_setpoint.hpp"
#include "robotics/dynamics/operational_space.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "robotics/types/spatial.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// A controller of one frame of a robot model in task space: joint state and
/// a Cartesian reference in, joint effort out. Parameters: `model`, `frame`,
/// `task` (pose: 6 rows linear; angular, position: 3 rows), `kp`, `kd` (one
/// per task row), `reference_timeout`, then the law's own (configure_law()).
///
/// Each tick: nothing until a state has been measured; a state of the wrong
/// size or not finite is a fault; control() runs the law; a non-finite tau is
/// a fault and is never published.
class TaskController : public Component {
 public:
  Input<JointState> state{this, "state", "measured joint state (n = model joints)"};
  Input<CartesianCommand> reference{this,
                                    "reference",
                                    "desired pose, twist and acceleration of the frame, base frame",
                                    {.required = false}};
  Output<JointEffort> effort{this, "effort", "commanded joint efforts (n), N*m or N"};

  /// The set-point logic (for tests and monitors: holding(), stale()).
  const TaskSetpoint& setpoint() const { return setpoint_; }

 protected:
  /// The specs of model, frame, task, kp, kd, reference_timeout, then `extra`.
  static std::vector<ParamSpec> param_specs(const GainDocs& gains,
                                            std::vector<ParamSpec> extra = {});
  /// The law's own parameters (after the model, frame, task and gains).
  virtual void configure_law(const Params& params) { (void)params; }
  /// Forgets the held pose. An override must call this one.
  void on_activate() override;
  /// The law: writes tau (n) for the measured state `s`. It must call
  /// read_setpoint() with the frame's pose of this tick before using
  /// setpoint(); returns false if that (or the law) faulted.
  virtual bool control(const Tick& tick, const JointState& s, JointVector& tau) noexcept = 0;
  /// Reads the reference (or holds `pose`); false after a fault.
  bool read_setpoint(const Tick& tick, const Eigen::Isometry3d& pose) noexcept {
    return setpoint_.read(*this, tick, reference, pose);
  }
  /// The pose error (6) of the set-point against `pose`, see pose_error().
  Eigen::Matrix<double, 6, 1> setpoint_error(const Eigen::Isometry3d& pose) const {
    return pose_error(setpoint_.position(), setpoint_.rotation(), pose);
  }

  Model model_;
  std::optional<Data> data_;  // sized at configure
  int frame_ = -1;            // the controlled frame's index in the model
  TaskSpace task_ = TaskSpace::kPose;
  TaskVector kp_;  // position gains (m), unit per GainDocs
  TaskVector kd_;  // velocity gains (m), unit per GainDocs

 private:
  void on_configure(const Params& params) final;
  UpdateStatus update(const Tick& tick) noexcept final;

  TaskSetpoint setpoint_;
};

}  // namespace ganglion::components
