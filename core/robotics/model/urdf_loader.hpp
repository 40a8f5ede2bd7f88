#pragma once
/// @file urdf_loader.hpp
/// Builds a Model from a URDF description, parsed by urdfdom.
///
/// Mapping: revolute and continuous joints become revolute joints (continuous
/// without position limits), prismatic joints prismatic; each moving link is
/// a body whose frame is the URDF link frame, with a Frame of the link's
/// name. A fixed joint is not a Model joint: its child link becomes a Frame
/// on the parent's body and its inertia is merged into that body (parallel
/// axis theorem); links fixed to the root are frames of the base. The root
/// link is the base. URDF <limit> gives position, velocity and effort limits
/// (acceleration and jerk stay unbounded), <dynamics damping friction> the
/// viscous and Coulomb friction. Floating and planar joints are rejected.

#include <string>

#include "robotics/model/model.hpp"

namespace ganglion {

/// Loads a URDF file. Throws std::runtime_error naming the file on any error.
Model load_urdf_file(const std::string& path);

/// Loads URDF XML text; `origin` names it in error messages.
Model load_urdf_string(const std::string& xml, const std::string& origin = "<string>");

}  // namespace ganglion
