#include "runtime/component_type.hpp"

#include <exception>

#include "runtime/errors.hpp"

namespace ganglion {

Component& instantiate(Graph& graph, const ComponentType& type, const std::string& name,
                       const std::string& group, const Params& given) {
  const std::string owner = "component '" + name + "' (" + type.name + ")";
  std::unique_ptr<Component> made;
  try {
    made = type.factory();
  } catch (...) {
    rethrow_owned(owner + ": factory failed: ");
  }
  if (!made) throw ConfigError(owner + ": factory returned no component");
  const Params params = resolve_params(type.params, given, owner);
  Component& c = graph.add(name, type.name, std::move(made), group, type.library);
  c.configure(params);
  return c;
}

}  // namespace ganglion
