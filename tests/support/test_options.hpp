#pragma once
/// @file test_options.hpp
/// Command-line scale and seed for randomized and stress tests, so a long run
/// can raise the count: `./runtime_buffers_test --count=100000000 --seed=7`.

#include <cstdint>

namespace ganglion::test {

/// Options parsed from argv by the shared doctest main.
struct Options {
  std::uint64_t count = 0;        ///< 0: each test uses its own default count
  std::uint64_t seed = 20261214;  ///< base seed for every seeded generator
};

/// The process-wide options.
Options& options();

/// The count a test should use: the command-line --count if given, else its default.
inline std::uint64_t count_or(std::uint64_t default_count) {
  return options().count != 0 ? options().count : default_count;
}

}  // namespace ganglion::test
