#pragma once
/// @file jerk_limited_otg.hpp
/// Online jerk-limited, time-optimal, multi-DoF synchronised trajectory
/// generation (our own, after the Ruckig interface: InputParameter in,
/// OutputParameter out, one update() per control cycle).
///
/// Contract. calculate() and update() never allocate, never throw and never
/// block; they may be called from a real-time thread. Errors come back as a
/// Result (result.hpp). update() re-plans whenever its input differs from the
/// previous call's, so the usual loop
///     while (otg.update(in, out) == Result::kWorking) { out.pass_to_input(in); ... }
/// re-plans every cycle from the state it commanded, and a target can change
/// at any time.
///
/// Algorithm (details in profile_solver.hpp and axis_planner.hpp):
///  1. Validate limits and states; reject states that must violate a limit.
///  2. Per DoF, the feasible durations (rest-to-rest DoFs: a closed-form
///     minimum, every longer duration feasible): closed-form extremal profiles of a
///     fixed duration (maximal and minimal final position; seven
///     constant-jerk segments: ramp, acceleration plateau, ramp, velocity
///     cruise, ramp, plateau, ramp) bound the reachable positions; the
///     durations at which the target lies between them form intervals whose
///     gaps are the blocked durations.
///  3. Synchronise: the earliest duration in every DoF's feasible set (time
///     sync), optionally scaled copies of the slowest DoF when the problem
///     is collinear (phase sync), or each DoF alone (none).
///  4. Each DoF's motion of that duration is the blend of its two extremal
///     profiles that ends exactly on target; the slowest DoF's is extremal,
///     hence time-optimal (up to the grid limitation documented in
///     profile_solver.hpp, which can only make a plan longer, never invalid).
///  The non-limiting DoFs' blends are valid but not unique: re-planning from
///  an intermediate state can choose a different (equally valid) shape for
///  them. update() passes the remaining duration of the trajectory it
///  follows as a hint, which keeps re-planning on the synchronised duration.
///  Near the end of a motion every DoF's feasible window shrinks to a sliver
///  next to its minimum transfer time, where the extremal profiles are
///  built with care (max_profile in profile_solver.cpp,
///  fixed_duration_motion in axis_motion.cpp): a profile of exactly the
///  requested duration, a lone surviving extremal shape, or two shapes in
///  either order. Time-
///  synchronised motions re-planned every 1 ms finish with the one-shot
///  plan (tested on 300 random 2-4 DoF motions, and 1000 more 3-DoF ones by
///  hand); one-DoF and phase-synchronised motions re-plan onto themselves.

#include "robotics/trajectory/axis_planner.hpp"
#include "robotics/trajectory/input_parameter.hpp"
#include "robotics/trajectory/output_parameter.hpp"
#include "robotics/trajectory/result.hpp"
#include "robotics/trajectory/trajectory.hpp"

namespace ganglion {

/// Online trajectory generator for N DoFs (Eigen::Dynamic: run-time count
/// up to kMaxJoints).
template <int N = Eigen::Dynamic>
class JerkLimitedOtg {
 public:
  static constexpr int kCapacity = Trajectory<N>::kCapacity;

  /// cycle_time: the control period update() advances by, s (> 0).
  explicit JerkLimitedOtg(double cycle_time = 0.001) : cycle_(cycle_time) {}

  /// Plans the trajectory for `in` from scratch. Never allocates or throws.
  Result calculate(const InputParameter<N>& in, Trajectory<N>& traj) const {
    return calculate(in, traj, 0.0);
  }

  /// As calculate(in, traj), also trying the duration `hint` (s): the
  /// remaining duration of a trajectory whose current state `in` holds.
  Result calculate(const InputParameter<N>& in, Trajectory<N>& traj, double hint) const {
    const int n = in.dofs();
    if (n < 1 || n > kCapacity || (N != Eigen::Dynamic && n != N)) {
      return Result::kErrorInvalidInput;
    }
    const DofVector<N>* all[] = {&in.current_velocity,    &in.current_acceleration,
                                 &in.target_position,     &in.target_velocity,
                                 &in.target_acceleration, &in.max_velocity,
                                 &in.max_acceleration,    &in.max_jerk};
    for (const DofVector<N>* v : all) {
      if (v->size() != n) return Result::kErrorInvalidInput;
    }
    if ((in.min_velocity && in.min_velocity->size() != n) ||
        (in.min_acceleration && in.min_acceleration->size() != n)) {
      return Result::kErrorInvalidInput;
    }
    AxisState start[kCapacity], target[kCapacity];
    AxisLimits lim[kCapacity];
    for (int i = 0; i < n; ++i) {
      start[i] =
          AxisState{in.current_position[i], in.current_velocity[i], in.current_acceleration[i]};
      target[i] =
          AxisState{in.target_position[i], in.target_velocity[i], in.target_acceleration[i]};
      lim[i].vmax = in.max_velocity[i];
      lim[i].vmin = in.min_velocity ? (*in.min_velocity)[i] : -in.max_velocity[i];
      lim[i].amax = in.max_acceleration[i];
      lim[i].amin = in.min_acceleration ? (*in.min_acceleration)[i] : -in.max_acceleration[i];
      lim[i].jmax = in.max_jerk[i];
    }
    PlanRequest req;
    req.n = n;
    req.start = start;
    req.target = target;
    req.limits = lim;
    req.interface = in.control_interface;
    req.synchronization = in.synchronization;
    req.minimum_duration = in.minimum_duration;
    req.hint = hint;
    const Result valid = validate(req);
    if (is_error(valid)) return valid;
    double duration = 0.0;
    const Result r = plan(req, traj.axes_.data(), duration);
    if (is_error(r)) return r;
    traj.duration_ = duration;
    traj.dofs_ = n;
    return Result::kWorking;
  }

  /// One control cycle: re-plans if `in` changed since the last call, then
  /// writes the state one cycle further along into `out`. Returns kWorking,
  /// kFinished once the trajectory's duration has elapsed, or an error (out
  /// is then unchanged). Never allocates or throws.
  Result update(const InputParameter<N>& in, OutputParameter<N>& out) {
    if (!has_last_ || in != last_) {
      const double hint = has_last_ ? out.trajectory.duration() - out.time : 0.0;
      const Result r = calculate(in, out.trajectory, hint);
      if (is_error(r)) return r;
      last_ = in;
      has_last_ = true;
      out.time = 0.0;
      out.new_calculation = true;
    } else {
      out.new_calculation = false;
    }
    out.time += cycle_;
    out.trajectory.at_time(out.time, out.new_position, out.new_velocity, out.new_acceleration,
                           out.new_jerk);
    return out.time >= out.trajectory.duration() ? Result::kFinished : Result::kWorking;
  }

  /// Forgets the last input, so the next update() re-plans.
  void reset() { has_last_ = false; }

  double cycle_time() const { return cycle_; }  ///< s

 private:
  double cycle_;
  InputParameter<N> last_;
  bool has_last_ = false;
};

}  // namespace ganglion
