#pragma once
/// @file inverse_kinematics.hpp
/// Numerical inverse kinematics: one differential-IK step for a real-time
/// loop, and an iterative solver built from it (numerical
/// solution: Jacobian transpose, pseudo-inverse, null space, damped
/// pseudo-inverse; Siciliano sec. 3.7; Buss, "Introduction to inverse
/// kinematics with Jacobian transpose, pseudoinverse and damped least squares").
///
/// Task error (base axes): e = [p_d - p ; orientation_error(R_d, R)] (6), m and
/// rad, or e = p_d - p (3) for a position-only task. Steps, with J the
/// geometric Jacobian rows of the task (m x n):
///   transpose:       dq = alpha J^T e,  alpha = <e, J J^T e> / |J J^T e|^2 (Buss eq. 8)
///   pseudo-inverse:  dq = J^T (J J^T)^-1 e               (right pseudo-inverse, n >= m)
///   damped LS:       dq = J^T (J J^T + lambda^2 I)^-1 e
/// Damping choice (Nakamura & Hanafusa 1986): with w = sqrt(det(J J^T)) the
/// manipulability, lambda^2 = lambda_max^2 (1 - w/w0)^2 when w < w0, else 0.
/// Away from singularities the step is Gauss-Newton (quadratic convergence,
/// exact solutions); near them it is damped so |dq| stays bounded. The
/// damping never moves the fixed point: dq = 0 only where e = 0.
/// Null space (redundant arms): dq += (I - J# J) k0 (q_rest - q), J# the
/// (damped) pseudo-inverse, pulls towards a rest posture without disturbing
/// the task to first order. Steps are scaled down to |dq|_inf <= max_step,
/// and the solver clamps q to the position limits after every step.
///
/// All functions are allocation-free and never throw; sizes are debug-asserted.

#include <cstdint>

#include <Eigen/Geometry>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"

namespace ganglion {

/// The differential-IK law.
enum class IkMethod { kJacobianTranspose, kPseudoInverse, kDampedLeastSquares };

/// What the target constrains.
enum class IkTask {
  kPose,      ///< position and orientation (6 rows)
  kPosition,  ///< position only (3 rows); the orientation is free
};

/// Why solve_ik stopped.
enum class IkStatus {
  kConverged,      ///< errors within both tolerances
  kMaxIterations,  ///< iteration budget spent (over all restarts); data.ik_q is the best iterate
};

/// Parameters of ik_step and solve_ik. Defaults suit a 7-DoF arm like the Panda:
/// tuned on random Panda poses (w0 = 1e-3 is about a tenth of its typical
/// manipulability; larger w0 damps too often and slows convergence; a Newton
/// attempt that has not converged in 50 steps rarely does, a restart is cheaper).
struct IkOptions {
  IkMethod method = IkMethod::kDampedLeastSquares;  ///< differential-IK law
  IkTask task = IkTask::kPose;                      ///< pose or position only
  double damping = 0.05;                            ///< lambda_max of the damped step, m (or rad)
  double manipulability_threshold = 1e-3;  ///< w0: damping starts below this manipulability
  double max_step = 0.5;                   ///< bound on |dq|_inf per step, rad or m
  double nullspace_gain = 0.0;             ///< k0 of the rest-posture task, 1/iteration; 0: off
  JointVector rest;  ///< rest posture (nq), rad or m; empty: the model's neutral()
  // Solver only:
  int max_iterations = 50;              ///< iterations per attempt
  int max_restarts = 50;                ///< extra attempts from random q within limits
  double position_tolerance = 1e-6;     ///< |p_d - p|, m
  double orientation_tolerance = 1e-6;  ///< |orientation error|, rad
  bool respect_limits = true;           ///< clamp q to [position_min, position_max] after each step
  std::uint64_t seed = 1;               ///< seed of the restart generator (deterministic results)
};

/// What solve_ik did.
struct IkResult {
  IkStatus status = IkStatus::kMaxIterations;  ///< why it stopped
  bool converged = false;                      ///< status == kConverged
  int iterations = 0;                          ///< steps taken, all attempts together
  int restarts = 0;                            ///< attempts after the first
  double position_error = 0.0;                 ///< final |p_d - p|, m
  double orientation_error = 0.0;  ///< final orientation error angle, rad (0 for kPosition)
};

/// Task error of frame `frame` at q w.r.t. `target` (6: m; rad, base axes),
/// running frame_forward_kinematics(q). For kPosition the angular part is 0.
Eigen::Matrix<double, 6, 1> ik_error(const Model& model, Data& data, const JointVector& q,
                                     int frame, const Eigen::Isometry3d& target, IkTask task);

/// One differential-IK step at q towards `target` for frame `frame`: writes
/// data.ik_dq (nq, rad or m) and returns it. q + dq is the next iterate; in a
/// velocity loop, dq / dt (with a gain) is the joint velocity command.
const JointVector& ik_step(const Model& model, Data& data, const JointVector& q, int frame,
                           const Eigen::Isometry3d& target, const IkOptions& options);

/// Iterates ik_step from q_init (then from random restarts) until both
/// tolerances are met or the budget is spent. Writes the solution (or the
/// best iterate) to data.ik_q. q_init: (nq), rad or m.
IkResult solve_ik(const Model& model, Data& data, int frame, const Eigen::Isometry3d& target,
                  const JointVector& q_init, const IkOptions& options = {});

}  // namespace ganglion
