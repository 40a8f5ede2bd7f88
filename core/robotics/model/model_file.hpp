#pragma once
/// @file model_file.hpp
/// Loads a robot model from a file, choosing the loader by extension.

#include <string>

#include "robotics/model/model.hpp"

namespace ganglion {

/// A URDF (`.urdf`) or a DH table (`.yaml`, `.yml`). Throws
/// std::invalid_argument naming the file for any other extension, and
/// whatever the loader throws (with the file name) for a bad file.
Model load_model_file(const std::string& path);

}  // namespace ganglion
