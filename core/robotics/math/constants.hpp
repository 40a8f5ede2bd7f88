#pragma once
/// @file constants.hpp
/// Numeric constants shared by the robotics library and the components.

#include <limits>

namespace ganglion {

/// +infinity: an unbounded limit (a joint without a position range, an
/// effort without a bound).
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace ganglion
