#include "runtime/errors.hpp"

#include <exception>

namespace ganglion {

// The key functions: the vtables and typeinfos of the error classes live here.
ConfigError::~ConfigError() = default;
LifecycleError::~LifecycleError() = default;
GraphError::~GraphError() = default;

void rethrow_owned(const std::string& context, const std::string& strip) {
  enum class Kind { kConfig, kLifecycle, kGraph } kind = Kind::kConfig;
  std::string message;
  std::vector<std::string> components;
  try {
    throw;
  } catch (const GraphError& e) {
    kind = Kind::kGraph;
    message = e.what();
    components = e.components();
  } catch (const LifecycleError& e) {
    kind = Kind::kLifecycle;
    message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "threw an exception that is not a std::exception";
  }
  // The original exception has been destroyed: only copies remain.
  if (!strip.empty() && message.rfind(strip, 0) == 0) message.erase(0, strip.size());
  switch (kind) {
    case Kind::kGraph:
      throw GraphError(context + message, std::move(components));
    case Kind::kLifecycle:
      throw LifecycleError(context + message);
    case Kind::kConfig:
      break;
  }
  throw ConfigError(context + message);
}

}  // namespace ganglion
