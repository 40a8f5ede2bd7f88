#pragma once
/// @file sample.hpp
/// A value as it travels between ports: with its time and sequence number.

#include <cstdint>

namespace ganglion {

/// One published value of an output port. `seq` counts the writes of that
/// output from 1; seq == 0 means "never written", so a reader can always tell
/// a missing value from a stale one.
template <class T>
struct Sample {
  T value{};                  ///< the payload (fixed capacity: copying never allocates)
  std::int64_t stamp_ns = 0;  ///< release time of the tick that wrote it, ns
  std::uint64_t seq = 0;      ///< 1 for the first write of the output, 0 if never written
};

}  // namespace ganglion
