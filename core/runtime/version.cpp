#include "runtime/version.hpp"

namespace ganglion {

std::uint32_t runtime_abi_version() {
  return kRuntimeAbiVersion;
}
const char* runtime_version() {
  return GANGLION_VERSION_STRING;
}

}  // namespace ganglion
