#pragma once
/// @file opspace_pd_gravity.hpp
/// controllers.opspace_pd_gravity: operational-space PD with gravity
/// compensation (seed 004 sec. 6.4; Siciliano eq. 8.110 with the geometric Jacobian).

#include <memory>
#include <vector>

#include "controllers/task_inputs.hpp"
#include "robotics/dynamics/operational_space.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "robotics/types/spatial.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// tau = J^T (Kp e + Kd (v_d - v)) + g(q) - P D_n qdot
///
/// for the frame `frame`, with J its geometric Jacobian in base axes (rows
/// linear; angular, or linear only for task "position"), v = J qdot, and
/// e the pose error of pose_error() (task_inputs.hpp): position error and the
/// rotation vector log(R_d R^T), which is consistent with the Jacobian's
/// angular rows. Kp, Kd are diagonal (per axis x y z rx ry rz), a stiffness
/// and a damping at the frame (N/m, N*m/rad; N*s/m, N*m*s/rad). At zero error
/// and zero velocity the output is exactly g(q). The last term is optional
/// joint damping D_n = null_damping I (N*m*s/rad) filtered by the
/// dynamically consistent null-space projector P = I - J^T Jbar^T
/// (operational_space.hpp, seed 000): it damps the self-motion of a redundant
/// arm without a task-space acceleration; with null_damping = 0 (the default)
/// the mass matrix is not computed at all.
/// Until a reference arrives, holds the pose of the first tick. A state of
/// the wrong size or not finite, or a bad reference, is a fault.
class OpspacePdGravity final : public Component {
 public:
  static constexpr const char* kType = "controllers.opspace_pd_gravity";
  static constexpr const char* kDoc =
      "operational-space PD + gravity: tau = J^T (kp e_x + kd (v_d - v)) + g(q)";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "measured joint state (n = model joints)"};
  Input<CartesianCommand> reference{
      this, "reference", "desired pose and twist of the frame, base frame", {.required = false}};
  Output<JointEffort> effort{this, "effort", "commanded joint efforts (n), N*m or N"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  Model model_;
  std::unique_ptr<Data> data_;  // sized at configure
  OperationalSpace os_;         // used only when null_damping > 0
  int frame_ = -1;
  TaskSpace task_ = TaskSpace::kPose;
  TaskVector kp_;              // (m), N/m; N*m/rad
  TaskVector kd_;              // (m), N*s/m; N*m*s/rad
  double null_damping_ = 0.0;  // N*m*s/rad or N*s/m
  TaskVector force_;           // task-space wrench (m), N; N*m
  TaskSetpoint setpoint_;
};

}  // namespace ganglion::components
