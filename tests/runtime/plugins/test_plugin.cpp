// ganglion_test_plugin: small components for loader and config tests.
//   test.gain     double -> double with feedthrough (to build cycles)
//   test.counter  writes 1, 2, 3, ...
//   test.sink     records nothing, takes a double
//   test.throws   its factory throws
//   test.bad_configure  its configure throws
//   test.bad_activate   its activate throws an exception type of this plugin
//   test.bad_deactivate its deactivate throws
//   test.throws_int     its configure throws an int
// and a service `test_service` whose attach throws an exception type of this
// plugin, and a command `test-command` that throws one: the runtime must copy
// their messages before this library can be unloaded.
#include <stdexcept>

#include "runtime/plugin.hpp"

namespace {

using namespace ganglion;

class Gain final : public Component {
 public:
  static constexpr const char* kType = "test.gain";
  static constexpr const char* kDoc = "out = gain * in";
  static std::vector<ParamSpec> param_specs() {
    return {param::real("gain", 1.0).range(-100.0, 100.0).doc("factor")};
  }
  Input<double> in{this, "in", "input"};
  Output<double> out{this, "out", "gain * in"};

 protected:
  void on_configure(const Params& p) override { gain_ = p.real("gain"); }
  UpdateStatus update(const Tick&) noexcept override {
    out.write(gain_ * in.value());
    return UpdateStatus::kOk;
  }

 private:
  double gain_ = 1.0;
};

class Counter final : public Component {
 public:
  static constexpr const char* kType = "test.counter";
  static constexpr const char* kDoc = "writes 1, 2, 3, ...";
  static std::vector<ParamSpec> param_specs() { return {}; }
  Output<double> out{this, "out", "count"};

 protected:
  UpdateStatus update(const Tick&) noexcept override {
    out.write(++n_);
    return UpdateStatus::kOk;
  }

 private:
  double n_ = 0;
};

class Sink final : public Component {
 public:
  static constexpr const char* kType = "test.sink";
  static constexpr const char* kDoc = "takes a double";
  static std::vector<ParamSpec> param_specs() { return {}; }
  Input<double> in{this, "in", "anything"};

 protected:
  UpdateStatus update(const Tick&) noexcept override { return UpdateStatus::kOk; }
};

class BadConfigure final : public Component {
 public:
  static constexpr const char* kType = "test.bad_configure";
  static constexpr const char* kDoc = "configure throws";
  static std::vector<ParamSpec> param_specs() { return {}; }

 protected:
  void on_configure(const Params&) override {
    throw std::runtime_error("no hardware on /dev/ttyX");
  }
  UpdateStatus update(const Tick&) noexcept override { return UpdateStatus::kOk; }
};

/// An exception type whose vtable, typeinfo and text live in this plugin.
struct PluginError final : std::exception {
  explicit PluginError(const char* text) : text_(text) {}
  const char* what() const noexcept override { return text_; }
  const char* text_;
};

class BadActivate final : public Component {
 public:
  static constexpr const char* kType = "test.bad_activate";
  static constexpr const char* kDoc = "activate throws";
  static std::vector<ParamSpec> param_specs() { return {}; }

 protected:
  void on_activate() override { throw PluginError("needs at least 2 waypoints"); }
  UpdateStatus update(const Tick&) noexcept override { return UpdateStatus::kOk; }
};

class BadDeactivate final : public Component {
 public:
  static constexpr const char* kType = "test.bad_deactivate";
  static constexpr const char* kDoc = "deactivate throws";
  static std::vector<ParamSpec> param_specs() { return {}; }

 protected:
  void on_deactivate() override { throw PluginError("brake did not engage"); }
  UpdateStatus update(const Tick&) noexcept override { return UpdateStatus::kOk; }
};

class ThrowsInt final : public Component {
 public:
  static constexpr const char* kType = "test.throws_int";
  static constexpr const char* kDoc = "configure throws 42";
  static std::vector<ParamSpec> param_specs() { return {}; }

 protected:
  void on_configure(const Params&) override { throw 42; }
  UpdateStatus update(const Tick&) noexcept override { return UpdateStatus::kOk; }
};

class BadService final : public Service {
 public:
  void attach(Graph&) override { throw PluginError("names an unknown port 'nowhere.out'"); }
  void start(const RunView&) override {}
  void stop() noexcept override {}
};

PluginDescriptor describe() {
  ComponentType throws{
      nullptr, "test.throws", "factory throws", {}, []() -> std::unique_ptr<Component> {
        throw std::runtime_error("out of licences");
      }};
  PluginDescriptor d{"ganglion_test_plugin",
                     "0.0.1",
                     kRuntimeAbiVersion,
                     {component_type<Gain>(), component_type<Counter>(), component_type<Sink>(),
                      component_type<BadConfigure>(), component_type<BadActivate>(),
                      component_type<BadDeactivate>(), component_type<ThrowsInt>(), throws}};
  d.services.push_back({nullptr, "test_service", "attach throws",
                        [](const ServiceSection&) -> std::unique_ptr<Service> {
                          return std::make_unique<BadService>();
                        }});
  d.commands.push_back({nullptr, "test-command", "throws",
                        [](const std::vector<std::string>&, std::ostream&, std::ostream&) -> int {
                          throw PluginError("the command failed");
                        }});
  return d;
}

}  // namespace

GANGLION_PLUGIN(describe)
