#pragma once
/// @file errors.hpp
/// Configuration-time exceptions. Real-time code never throws: update()
/// reports a fault through Component::fault() instead.

#include <stdexcept>
#include <string>
#include <vector>

namespace ganglion {

/// A configuration-time error: a bad parameter, connection, graph or file.
/// The message names the thing, what was expected and what was found.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A lifecycle transition that is not allowed from the current state.
class LifecycleError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// A graph that cannot be built or scheduled: unknown port, type mismatch,
/// unconnected input, zero-delay cycle. `components` names the components
/// involved (for a cycle, in cycle order), so that a config loader can point
/// at the lines that declared them.
class GraphError : public ConfigError {
 public:
  explicit GraphError(const std::string& message, std::vector<std::string> components = {})
      : ConfigError(message), components_(std::move(components)) {}
  const std::vector<std::string>& components() const { return components_; }

 private:
  std::vector<std::string> components_;
};

}  // namespace ganglion
