#pragma once
/// @file telemetry.hpp
/// The telemetry tap: how real-time code gets log lines and samples to
/// non-real-time consumers (the console, a recorder, the DDS bridge).
///
/// Contract
/// - Each rate group owns one LogQueue (an SpscRing of fixed-size records):
///   the group's thread is its only producer, one non-RT drain thread its
///   only consumer. Components write to it through Component::log(), which
///   formats into the record in place: no allocation, no locks, no I/O.
///   When the queue is full the line is dropped and counted.
/// - Samples of any output can be tapped (Graph::tap): the tap is a
///   QueueChannel fed by the writer's executor like any other connection
///   and read by one non-RT thread.

#include <cstdint>

#include "runtime/spsc_ring.hpp"

namespace ganglion {

/// Severity of a log line.
enum class LogLevel : std::uint8_t { kDebug, kInfo, kWarning, kError };

/// "debug", "info", "warning", "error".
const char* to_string(LogLevel level);

/// One log line as it crosses from a real-time thread. Fixed size.
struct LogRecord {
  static constexpr std::size_t kTextCapacity = 160;

  std::int64_t time_ns = 0;         ///< release time of the tick that logged it
  const char* component = nullptr;  ///< name of the component (owned by it)
  LogLevel level = LogLevel::kInfo;
  char text[kTextCapacity] = {};  ///< NUL-terminated, truncated if longer
};

/// The per-group queue of log records.
using LogQueue = SpscRing<LogRecord>;

}  // namespace ganglion
