#pragma once
/// @file cache_line.hpp
/// The cache-line size used to pad hot atomics apart (x86-64 and most ARM64).

#include <cstddef>

namespace ganglion {

/// Bytes per cache line. Fixed rather than taken from
/// std::hardware_destructive_interference_size, whose value GCC warns may
/// change between compiler versions (an ABI hazard for plugins).
inline constexpr std::size_t kCacheLine = 64;

}  // namespace ganglion
