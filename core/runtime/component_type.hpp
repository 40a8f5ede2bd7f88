#pragma once
/// @file component_type.hpp
/// A component type as the graph and the command line see it: name, doc,
/// declared parameters and a factory. Plugins export lists of these.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/component.hpp"
#include "runtime/graph.hpp"
#include "runtime/params.hpp"

namespace ganglion {

/// Everything needed to make and describe components of one type.
struct ComponentType {
  /// Keeps the plugin library that holds the factory's code loaded for as
  /// long as this type, or a component made from it, exists. Declared
  /// first so that it is released last. Empty for built-in types.
  std::shared_ptr<const void> library;
  std::string name;               ///< role-prefixed: "controllers.pd"
  std::string doc;                ///< one line
  std::vector<ParamSpec> params;  ///< declared parameters
  std::function<std::unique_ptr<Component>()> factory;
};

/// The ComponentType of a class C that declares
///     static constexpr const char* kType = "controllers.pd";
///     static constexpr const char* kDoc = "one line";
///     static std::vector<ParamSpec> param_specs();
template <class C>
ComponentType component_type() {
  return ComponentType{nullptr, C::kType, C::kDoc, C::param_specs(),
                       [] { return std::unique_ptr<Component>(std::make_unique<C>()); }};
}

/// Makes a component of `type`, checks `given` against the type's declared
/// parameters (defaults filled in), configures it and adds it to `group` of
/// `graph` as `name`. Errors name the component and its type.
Component& instantiate(Graph& graph, const ComponentType& type, const std::string& name,
                       const std::string& group, const Params& given);

}  // namespace ganglion
