#pragma once
/// @file encoder.hpp
/// sensors.encoder: a joint position encoder with optional seeded Gaussian
/// noise and quantisation.

#include <cstdint>
#include <random>
#include <vector>

#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Measures joint positions the way an incremental or absolute encoder does.
/// For each joint i, with resolution r_i and noise standard deviation s_i:
///     y_i = r_i * round((q_i + s_i * n_i) / r_i)     (r_i > 0)
///     y_i = q_i + s_i * n_i                           (r_i = 0)
/// where n_i ~ N(0, 1) and round() rounds to the nearest integer, halves away
/// from zero (std::round). The noise is added before quantisation, so every
/// output lies exactly on the encoder's grid (a multiple of r_i), as a real
/// encoder's count does.
///
/// An encoder measures position only: by default the output's qdot and
/// effort are zero (pair it with estimators.velocity). With
/// `pass_through: true` they are copied unchanged from the input, which
/// models a drive that reports velocity and effort of its own.
///
/// The noise comes from one std::mt19937_64 seeded with `seed` at every
/// activation and std::normal_distribution (both allocation-free), drawn in
/// joint order, one draw per joint with s_i > 0 per fresh input. The same
/// seed and inputs give the same outputs, run after run (with the same
/// standard library). A stale input is not measured again (no output that
/// tick). A wrongly sized or non-finite input is a fault.
class Encoder final : public Component {
 public:
  static constexpr const char* kType = "sensors.encoder";
  static constexpr const char* kDoc =
      "joint encoder: q + seeded Gaussian noise, quantised to a resolution; qdot/effort zero or "
      "passed through";
  static std::vector<ParamSpec> param_specs();

  Input<JointState> state{this, "state", "true joint state (n)"};
  /// (Ports of a component have distinct names, so the output is not also called "state".)
  Output<JointState> measured{this, "measured", "measured joint state (n)"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  int n_ = 0;                  // joints, 0: any (no per-joint parameter given)
  JointVector resolution_;     // quantisation step (n), rad or m; 0 = none
  JointVector noise_stddev_;   // noise standard deviation (n), rad or m; 0 = none
  bool pass_through_ = false;  // copy qdot and effort from the input
  std::uint64_t seed_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace ganglion::components
