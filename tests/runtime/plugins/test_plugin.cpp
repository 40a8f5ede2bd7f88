// ganglion_test_plugin: small components for loader and config tests.
//   test.gain     double -> double with feedthrough (to build cycles)
//   test.counter  writes 1, 2, 3, ...
//   test.sink     records nothing, takes a double
//   test.throws   its factory throws
//   test.bad_configure  its configure throws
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

PluginDescriptor describe() {
  ComponentType throws{
      nullptr, "test.throws", "factory throws", {}, []() -> std::unique_ptr<Component> {
        throw std::runtime_error("out of licences");
      }};
  return {"ganglion_test_plugin",
          "0.0.1",
          kRuntimeAbiVersion,
          {component_type<Gain>(), component_type<Counter>(), component_type<Sink>(),
           component_type<BadConfigure>(), throws}};
}

}  // namespace

GANGLION_PLUGIN(describe)
