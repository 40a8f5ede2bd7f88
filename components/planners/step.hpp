#pragma once
/// @file step.hpp
/// planners.step: a step reference, the classic test input of second-order systems
/// (Ogata 2010).

#include <vector>

#include "robotics/types/joint_command.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Publishes q_ref = initial before step_time and final from then on, with
/// zero velocity, acceleration and feed-forward effort.
class Step final : public Component {
 public:
  static constexpr const char* kType = "planners.step";
  static constexpr const char* kDoc = "step reference from 'initial' to 'final' at 'step_time'";
  static std::vector<ParamSpec> param_specs();

  Output<JointCommand> reference{this, "reference", "joint reference (n)"};

 protected:
  void on_configure(const Params& params) override;
  UpdateStatus update(const Tick& tick) noexcept override;

 private:
  JointCommand before_, after_;  // references before and after the step (n)
  double step_time_ = 0.0;       // s
};

}  // namespace ganglion::components
