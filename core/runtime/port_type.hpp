#pragma once
/// @file port_type.hpp
/// Run-time names of port value types, used to type-check connections and
/// to print ports. A value type names itself with a static member
///     static constexpr const char* kTypeName = "JointState";
/// (this keeps the runtime free of any dependency on the types it carries);
/// arithmetic types are named here.

#include <concepts>
#include <cstdint>

namespace ganglion {

/// Types that carry their own name.
template <class T>
concept SelfNamedPortType = requires {
  { T::kTypeName } -> std::convertible_to<const char*>;
};

/// Names of the built-in port types; specialise for a type you cannot edit.
template <class T>
struct PortTypeName;
template <>
struct PortTypeName<double> {
  static constexpr const char* value = "double";
};
template <>
struct PortTypeName<std::int64_t> {
  static constexpr const char* value = "int64";
};
template <>
struct PortTypeName<bool> {
  static constexpr const char* value = "bool";
};

/// The run-time name of port value type T.
template <class T>
constexpr const char* port_type_name() {
  if constexpr (SelfNamedPortType<T>) {
    return T::kTypeName;
  } else {
    return PortTypeName<T>::value;
  }
}

}  // namespace ganglion
