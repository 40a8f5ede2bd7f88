#pragma once
/// @file publish_effort.hpp
/// The end of every controller's tick.

#include "robotics/types/joint_command.hpp"
#include "runtime/component.hpp"

namespace ganglion::components {

/// Publishes the effort written into `effort.value()` if it is finite; else
/// faults `owner` ("computed effort is not finite") and publishes nothing,
/// so the actuator guard downstream sees its command go stale and holds.
/// Returns the tick's status. Real-time safe.
UpdateStatus publish_effort(Component& owner, Output<JointEffort>& effort) noexcept;

}  // namespace ganglion::components
