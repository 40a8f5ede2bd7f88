#pragma once
/// @file velocity.hpp
/// estimators.velocity: joint velocities from measured positions by filtered
/// differentiation (the "dirty derivative").

#include <cstdint>
#include <vector>

#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Estimates qdot from q with the dirty derivative H(s) = s / (tau s + 1),
/// tau = 1 / (2 pi f_c): a differentiator below f_c, a gain 1/tau above.
/// f_c (`cutoff_hz`) is the -3 dB frequency of the low-pass that follows the
/// differentiation: |H(j w)| = w / sqrt(1 + (w tau)^2), which is the ideal
/// derivative's gain w divided by sqrt(2) at w = 2 pi f_c.
///
/// Discretised with the backward-Euler rule s -> (1 - z^-1) / T, which is a
/// backward difference through a first-order low-pass:
///     v_k = a v_{k-1} + (1 - a) (q_k - q_{k-1}) / T_k,   a = tau / (tau + T_k),
/// T_k the time between the two samples' stamps (so the estimate is right
/// whatever the writer's rate). The filter is stable and free of ringing for
/// every T (unlike the bilinear rule, whose pole goes negative for T > 2 tau).
/// Its discrete response is H(z) = (1 - z^-1) / (tau + T - tau z^-1).
///
/// The first sample after activation gives qdot = 0 (no difference yet).
/// q and effort are passed through. A stale input is not differentiated
/// again (no output that tick). A sample whose stamp does not advance, a
/// change of joint count, or a non-finite q is a fault.
class VelocityEstimator final : public Component {
 public:
  static constexpr const char* kType = "estimators.velocity";
  static constexpr const char* kDoc =
      "joint velocity by backward difference through a first-order low-pass (cutoff_hz = -3 dB)";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "measured joint positions (n); qdot is ignored"};
  /// (Ports of a component have distinct names, so the output is not also called "state".)
  Output<JointState> estimate{this, "estimate",
                              "q and effort passed through, qdot estimated (n), rad/s or m/s"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  double tau_ = 0.0;          // filter time constant 1 / (2 pi f_c), s
  bool primed_ = false;       // a previous sample exists
  std::int64_t last_ns_ = 0;  // stamp of the previous sample, ns
  JointVector last_q_;        // previous q (n)
  JointVector qdot_;          // current estimate (n)
};

}  // namespace ganglion::components
