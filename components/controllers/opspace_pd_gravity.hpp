#pragma once
/// @file opspace_pd_gravity.hpp
/// controllers.opspace_pd_gravity: operational-space PD with gravity
/// compensation (the RRP course report, sec. 6.4; Siciliano eq. 8.110 with the
/// geometric Jacobian).

#include <vector>

#include "common/task_controller.hpp"
#include "robotics/dynamics/operational_space.hpp"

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
/// (operational_space.hpp, Khatib 1987): it damps the self-motion of a redundant
/// arm without a task-space acceleration; with null_damping = 0 (the default)
/// the mass matrix is not computed at all.
/// The set-point, its hold and reference_timeout, and the faults are
/// TaskController's (common/task_controller.hpp).
class OpspacePdGravity final : public TaskController {
 public:
  static constexpr const char* kType = "controllers.opspace_pd_gravity";
  static constexpr const char* kDoc =
      "operational-space PD + gravity: tau = J^T (kp e_x + kd (v_d - v)) + g(q)";
  static std::vector<ParamSpec> param_specs();

 protected:
  void configure_law(const Params& params) override;
  bool control(const Tick& tick, const JointState& s, JointVector& tau) noexcept override;

 private:
  OperationalSpace os_;        // used only when null_damping > 0
  double null_damping_ = 0.0;  // N*m*s/rad or N*s/m
  TaskVector force_;           // task-space wrench (m), N; N*m
};

}  // namespace ganglion::components
