#pragma once
/// @file point_mass.hpp
/// sim.point_mass: n independent point masses on a line, m x'' = u — the
/// plant of the mass-spring-damper demo (apps/demo/mass_spring.hpp).

#include <vector>

#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Integrates m x'' = u with the semi-implicit (symplectic) Euler method:
///     v_{k+1} = v_k + dt u_k / m,   x_{k+1} = x_k + dt v_{k+1}.
/// update() publishes the state x_k, v_k (it depends on state only, so the
/// effort input has no feedthrough); advance() integrates with this tick's
/// effort u_k. A non-finite or wrongly sized effort is a fault: the plant
/// holds its state and enters `error`.
class PointMass final : public Component {
 public:
  static constexpr const char* kType = "sim.point_mass";
  static constexpr const char* kDoc = "n point masses m x'' = u, semi-implicit Euler";
  static std::vector<ParamSpec> param_specs();

  Input<JointEffort> effort{
      this, "effort", "applied force per mass (n), N", {.required = false, .feedthrough = false}};
  Output<JointState> state{this, "state", "position (m), velocity (m/s), applied force (N)"};

 protected:
  void on_configure(const Params& params) override;
  void on_activate() override;
  UpdateStatus update(const Tick& tick) noexcept override;
  void advance(const Tick& tick) noexcept override;

 private:
  double mass_ = 1.0;    // kg
  JointVector x0_, v0_;  // initial positions (n), m; velocities (n), m/s
  JointState now_;       // current state (n)
};

}  // namespace ganglion::components
