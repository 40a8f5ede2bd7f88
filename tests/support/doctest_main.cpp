// doctest's main, plus the project's own command-line options:
//   --count=N   scale for randomized and stress tests (see test_options.hpp)
//   --seed=S    base seed for randomized tests
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <string_view>

#include "support/test_options.hpp"

namespace ganglion::test {

Options& options() {
  static Options opts;
  return opts;
}

}  // namespace ganglion::test

int main(int argc, char** argv) {
  auto& opts = ganglion::test::options();
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (arg.starts_with("--count=")) opts.count = std::strtoull(argv[i] + 8, nullptr, 10);
    if (arg.starts_with("--seed=")) opts.seed = std::strtoull(argv[i] + 7, nullptr, 10);
  }
  doctest::Context context;
  context.applyCommandLine(argc, argv);
  return context.run();
}
