// The ganglion command line; see cli.hpp.
#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  return ganglion::cli::main(argc, argv, std::cout, std::cerr);
}
