// A plugin that provides a type name ganglion_test_plugin already provides.
#include "runtime/plugin.hpp"

namespace {
class Other final : public ganglion::Component {
 public:
  static constexpr const char* kType = "test.gain";
  static constexpr const char* kDoc = "a second test.gain";
  static std::vector<ganglion::ParamSpec> param_specs() { return {}; }

 protected:
  ganglion::UpdateStatus update(const ganglion::Tick&) noexcept override {
    return ganglion::UpdateStatus::kOk;
  }
};
ganglion::PluginDescriptor describe() {
  return {"duplicate", "1.0", ganglion::kRuntimeAbiVersion, {ganglion::component_type<Other>()}};
}
}  // namespace

GANGLION_PLUGIN(describe)
