// main() shared by every ganglion benchmark executable.
#include "bench/ratio_reporter.hpp"

int main(int argc, char** argv) {
  return ganglion::bench::run_benchmarks(argc, argv);
}
