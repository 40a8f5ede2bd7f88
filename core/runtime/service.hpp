#pragma once
/// @file service.hpp
/// Services: non-real-time attachments to a running graph, each configured
/// by a top-level section of the config named after it (`record:`, `dds:`),
/// each running beside the executor on threads of its own (or on the thread
/// that drives the run). A service touches the graph only through telemetry
/// taps (Graph::tap, Graph::record) and feeds (Graph::feed): the real-time
/// threads never call into a service, never wait for one.
///
/// Life of a service, driven by whoever runs the graph (`ganglion run`, tests):
///
///   make(section)            configuration time: parse and check the section (may throw
///                            ConfigError naming file:line:column, what was expected, what found);
///                            no threads, files or network yet (`ganglion check` makes services)
///   attach(graph)            before Graph::finalize(): add taps and feeds (may throw); the
///                            builders do this and keep the service in Graph::services()
///   start(run)               after the executor has started (may throw: the run is stopped)
///   poll()                   repeatedly from the driving thread: between the slices of a
///                            deterministic run (so a recorder loses nothing), about every
///                            100 ms in real time; must not block for long
///   stop()                   after the executor has stopped: drain, flush, join threads
///
/// A plugin provides services through PluginDescriptor::services; the
/// runtime provides `record` itself (recorder.hpp). A config section whose
/// name no loaded plugin provides is an error that lists the known ones.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace ganglion {

class Graph;
class Component;
struct GroupStatistics;

/// A top-level config section, as handed to a service's factory.
struct ServiceSection {
  std::string name;              ///< the key: "dds"
  std::string file;              ///< the config file it was written in
  const YAML::Node* node;        ///< its value (yaml-cpp; valid during make() only)
  std::string config_directory;  ///< for resolving relative paths in the section
};

/// What a service may ask of the run it is attached to. Valid from start()
/// until stop() returns. In a real-time run callable from any thread; in a
/// deterministic run only from the driving thread (in start(), poll() and
/// stop()), since the simulated clock belongs to that thread.
class RunView {
 public:
  virtual ~RunView() = default;
  /// True for the real-time executor, false for a deterministic run.
  virtual bool realtime() const = 0;
  /// Time of the run: simulated (deterministic) or since t0 (real time), ns.
  virtual std::int64_t now_ns() const = 0;
  /// Per-group loop statistics of a real-time run (empty for a deterministic run).
  virtual std::vector<const GroupStatistics*> statistics() const = 0;
  /// Every component (state() and fault_reason() are safe to read from any thread).
  virtual std::vector<const Component*> components() const = 0;
};

/// One service instance.
class Service {
 public:
  virtual ~Service() = default;
  /// Adds the taps and feeds the service needs. Called once, before finalize().
  virtual void attach(Graph& graph) = 0;
  /// The run has started.
  virtual void start(const RunView& run) = 0;
  /// Work to do on the driving thread (see the file comment). Default: none.
  virtual void poll() {}
  /// The run has stopped: finish, flush, join. Must not throw.
  virtual void stop() noexcept = 0;
  /// One line per problem seen while running (dropped samples, rejected
  /// inputs), printed at the end of a run. Default: none.
  virtual std::vector<std::string> report() const { return {}; }
  /// The service itself; the runtime's wrapper around a plugin's service
  /// returns the plugin's object (for tests and tools that look inside it).
  virtual Service* target() { return this; }
};

/// A kind of service, as a plugin declares it.
struct ServiceType {
  /// Set by the registry: the plugin that provides the service. Declared
  /// first so that it is released last: `make` (its code is in the plugin)
  /// must be destroyed while the library is still loaded.
  std::shared_ptr<const void> library;
  std::string section;  ///< the config key it handles: "dds"
  std::string doc;      ///< one line for `ganglion list`
  std::function<std::unique_ptr<Service>(const ServiceSection&)> make;
};

}  // namespace ganglion
