#pragma once
/// @file limits.hpp
/// actuators.limits: the last component before the motors (or the plant):
/// effort limits, and a guard that switches to a safe hold on a bad command.

#include <cstdint>
#include <memory>
#include <vector>

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// What actuators.limits is doing, published on its `status` output.
enum class ActuatorStatus : std::int64_t {
  kPassing = 0,  ///< the command is passed through, within the limits
  kClamped = 1,  ///< the command is passed through, at least one joint clamped this tick
  kWaiting = 2,  ///< no command yet: publishing the hold effort (not tripped)
  kTripped = 3,  ///< tripped: publishing the hold effort until re-activated
};

/// Passes the `command` effort through, clamping each joint to
/// [-limit_i, limit_i], limit_i = min(the model's effort limit, effort_limit[i])
/// (either may be absent; at least one must give n).
///
/// It trips when the command has the wrong number of joints or a NaN/Inf
/// entry, when the command is older than `command_timeout` (the controller
/// stopped publishing, e.g. it faulted), or when the connected state is
/// wrongly sized or not finite. It then latches the reason (trip_reason(),
/// logged once at warning level) and, from that tick on, publishes the safe
/// hold instead of any command:
///
///     tau = clamp(g(q) + hold_kp (q_trip - q) - hold_kd qdot)
///
/// with q_trip the last valid measured position before the trip, g(q) from
/// the `model` (zero without a model), and the measured state of each tick.
/// Without a valid state this tick (none connected, or the state itself is
/// bad) the hold is clamp(g(q_trip)), or zero effort if no valid state was
/// ever seen. The same hold effort is published while waiting for the
/// first command after activation. It stays tripped until it is deactivated
/// and activated again (or reset and configured again); a good command does
/// not clear it.
///
/// On deactivation (the executor has stopped its threads by then) it
/// publishes the hold effort once more, at the last valid state, so that a
/// drive reading its output after the run sees the safe command, not the last one.
///
/// It never enters `error` on bad input: an actuator in `error` would no
/// longer be updated, and the plant or drive would keep seeing its last
/// (stale, possibly bad) effort; a tripped guard keeps publishing the hold
/// every tick instead. Only its own configuration can fail.
class Limits final : public Component {
 public:
  static constexpr const char* kType = "actuators.limits";
  static constexpr const char* kDoc =
      "effort limits and NaN/Inf/stale-command guard with a safe hold (g(q) + PD at q_trip)";
  static std::vector<ParamSpec> param_specs();

  Input<JointEffort> command{this, "command", "requested joint efforts (n), N*m or N"};
  Input<JointState> state{
      this, "state", "measured joint state (n), for the hold (optional)", {.required = false}};
  Output<JointEffort> effort{this, "effort",
                             "joint efforts to apply (n), N*m or N, within the limits"};
  Output<std::int64_t> status{this, "status",
                              "0 passing, 1 clamped, 2 waiting for a command, 3 tripped"};

  /// True once tripped (until re-activation).
  bool tripped() const { return tripped_; }
  /// Why it tripped ("" if it has not).
  const char* trip_reason() const { return reason_; }
  /// Per-joint limits in use (n), N*m or N.
  const JointVector& limits() const { return limit_; }
  /// Ticks in which some joint was clamped, since activation.
  std::uint64_t clamped_ticks() const { return clamped_ticks_; }

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  void on_deactivate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  void trip(const char* reason) noexcept;
  bool state_valid() const noexcept;
  void write_hold(const JointState* s) noexcept;

  std::unique_ptr<Model> model_;  // null without a `model` param
  std::unique_ptr<Data> data_;
  int n_ = 0;
  JointVector limit_;            // (n), N*m or N, +inf where none
  JointVector hold_kp_;          // (n), N*m/rad or N/m
  JointVector hold_kd_;          // (n), N*m*s/rad or N*s/m
  JointVector q_trip_;           // last valid measured position (n)
  std::int64_t timeout_ns_ = 0;  // 0: no staleness check
  bool have_q_ = false;
  bool tripped_ = false;
  std::uint64_t clamped_ticks_ = 0;
  char reason_[96] = {};
};

}  // namespace ganglion::components
