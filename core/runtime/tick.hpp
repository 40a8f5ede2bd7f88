#pragma once
/// @file tick.hpp
/// The time of one periodic update.

#include <cstdint>

namespace ganglion {

/// What an executor tells a component at each update: the release time of
/// this tick, the group's period and the tick's index. Times are integer
/// nanoseconds so that the deterministic executor is exact and bit-identical;
/// tick k of a group with period P is released at k * P.
struct Tick {
  std::int64_t time_ns = 0;    ///< release time of this tick, ns since the run started
  std::int64_t period_ns = 0;  ///< period of the rate group, ns
  std::uint64_t index = 0;     ///< 0 for the first tick after activation
  /// True once an emergency stop has been requested for the run
  /// (Graph::request_emergency_stop: a signal, a DDS command, a supervisor):
  /// every actuator guard holds from this tick on. It stays true until the
  /// run ends.
  bool emergency_stop = false;

  /// Release time in seconds.
  double time() const { return static_cast<double>(time_ns) * 1e-9; }
  /// Period in seconds.
  double period() const { return static_cast<double>(period_ns) * 1e-9; }
};

}  // namespace ganglion
