#pragma once
/// @file errors.hpp
/// Configuration-time exceptions. Real-time code never throws: update()
/// reports a fault through Component::fault() instead.
///
/// Nothing a plugin creates may outlive its library: an exception object
/// thrown by plugin code (its vtable, its typeinfo, its what() text may all
/// live in the plugin) must be gone before the plugin can be unloaded, and
/// that happens while the error unwinds past the owner of the plugins. So
/// every call from the runtime into plugin code (factories, lifecycle
/// callbacks, services, commands) catches what it throws and rethrows it
/// with rethrow_owned(): a new exception of the runtime's, carrying a copy
/// of the message. The classes below have their key functions in the runtime
/// library (errors.cpp), so that even one a plugin throws uses the runtime's
/// vtable.

#include <stdexcept>
#include <string>
#include <vector>

namespace ganglion {

/// A configuration-time error: a bad parameter, connection, graph or file.
/// The message names the thing, what was expected and what was found.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~ConfigError() override;
};

/// A lifecycle transition that is not allowed from the current state.
class LifecycleError : public ConfigError {
 public:
  using ConfigError::ConfigError;
  ~LifecycleError() override;
};

/// A graph that cannot be built or scheduled: unknown port, type mismatch,
/// unconnected input, zero-delay cycle. `components` names the components
/// involved (for a cycle, in cycle order), so that a config loader can point
/// at the lines that declared them.
class GraphError : public ConfigError {
 public:
  explicit GraphError(const std::string& message, std::vector<std::string> components = {})
      : ConfigError(message), components_(std::move(components)) {}
  ~GraphError() override;
  const std::vector<std::string>& components() const { return components_; }

 private:
  std::vector<std::string> components_;
};

/// Call only inside a catch block: ends the handling of the current
/// exception (destroying a plugin's exception object while its code is still
/// loaded) and throws, from the runtime, the same kind of error (GraphError,
/// LifecycleError or ConfigError) with `context` + its message. An exception
/// that is not a std::exception (`throw 42`) becomes a ConfigError that says so.
/// A message that starts with `strip` (e.g. a component's label the context
/// repeats) loses that start first.
[[noreturn]] void rethrow_owned(const std::string& context, const std::string& strip = {});

}  // namespace ganglion
