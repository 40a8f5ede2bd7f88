// A controller written outside the ganglion tree: a joint-space virtual
// spring-damper that holds a posture q0, with gravity compensation (PD plus
// gravity, Takegaki and Arimoto 1981; Siciliano et al. 2009, sec. 8.5.2),
//     tau = k (q0 - q) - d qdot + g(q),
// with one stiffness k and one damping d for every joint, and g(q) the
// gravity efforts of the robot model. g cancels the arm's weight, so for any
// k > 0 and d > 0 the arm comes to rest at q0 exactly, with no offset left by
// gravity (with a model that matches the robot).
//
// How a component gets the robot model (README.md, "The robot model"):
//   - a path parameter, model_param() (param::path("model")), names the
//     file; the graph builder resolves a relative path against the folder of
//     the config;
//   - on_configure() loads it with load_model_param() (load_model_file():
//     URDF or DH .yaml, with a message naming the parameter and the file) and
//     sizes this component's own Data workspace from it: both allocate, so
//     both happen here, once;
//   - update() calls the algorithms (gravity(), rnea(), ...) with the Model
//     and that Data: they write into the Data and never allocate.
// The pieces marked "kit" come from ganglion::component_kit (the headers
// under common/), which every standard component uses too: the model and
// joint-vector parameters, the state check, the effort check at the end of
// the tick. A controller with a reference input derives from its
// JointController or ModelJointController instead and writes only its law.
#include <optional>
#include <string>
#include <vector>

#include "common/joint_setpoint.hpp"
#include "common/model_params.hpp"
#include "common/publish_effort.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/plugin.hpp"

namespace my {

/// Holds a posture: tau = k (q0 - q) - d qdot + g(q). Its ports follow the
/// model's joint order; a state of another size, or not finite, is a fault.
class SpringDamper final : public ganglion::Component {
 public:
  static constexpr const char* kType = "controllers.my_spring_damper";
  static constexpr const char* kDoc = "holds a posture: tau = k (q0 - q) - d qdot + g(q)";
  static std::vector<ganglion::ParamSpec> param_specs() {
    namespace param = ganglion::param;
    return {
        ganglion::components::model_param(),  // kit
        param::real("stiffness", 50.0)
            .range(0.0, 1e6)
            .unit("N*m/rad or N/m")
            .doc("k, the same for every joint"),
        param::real("damping", 5.0)
            .range(0.0, 1e6)
            .unit("N*m*s/rad or N*s/m")
            .doc("d, the same for every joint"),
        param::real_vector("posture")
            .range(-1e3, 1e3)
            .unit("rad or m")
            .doc("q0, one entry per model joint"),
    };
  }

  ganglion::Input<ganglion::JointState> state{this, "state", "measured joint state (n)"};
  ganglion::Output<ganglion::JointEffort> effort{this, "effort", "joint efforts (n), N*m or N"};

 protected:
  // Configuration time: load the model, size the workspace, read and check
  // the parameters. May allocate; throws ConfigError naming what is wrong.
  void on_configure(const ganglion::Params& params) override {
    namespace kit = ganglion::components;
    model_ = kit::load_model_param(params);
    data_.emplace(model_);
    k_ = params.real("stiffness");
    d_ = params.real("damping");
    q0_ = kit::joint_vector_param(params, "posture", model_);
  }

  // Real time: no allocation, no locks, no I/O, no exceptions. A problem is
  // reported with fault(), which puts this component in its error state;
  // the actuator guard downstream then holds the robot.
  ganglion::UpdateStatus update(const ganglion::Tick&) noexcept override {
    namespace kit = ganglion::components;
    if (!state.has_value()) return ganglion::UpdateStatus::kOk;  // nothing measured yet
    const ganglion::JointState& s = state.value();
    // kit: a state of the wrong size or not finite faults this component.
    if (!kit::check_joint_state(*this, s, model_.nq())) return ganglion::UpdateStatus::kFault;
    // gravity() runs RNEA at zero velocity and acceleration into data_ and
    // returns a reference to data_->tau: g(q) (n), N*m or N.
    effort.value().tau = k_ * (q0_ - s.q) - d_ * s.qdot + ganglion::gravity(model_, *data_, s.q);
    // kit: publishes if finite, else faults (the guard downstream then holds).
    return kit::publish_effort(*this, effort);
  }

 private:
  ganglion::Model model_;               // the robot, loaded at configure; immutable after
  std::optional<ganglion::Data> data_;  // workspace sized from model_ at configure
  double k_ = 0;                        // stiffness, N*m/rad or N/m
  double d_ = 0;                        // damping, N*m*s/rad or N*s/m
  ganglion::JointVector q0_;            // posture (n), rad or m
};

ganglion::PluginDescriptor describe() {
  // GANGLION_PLUGIN_VERSION is the project version in CMakeLists.txt.
  return {"my_controllers",
          GANGLION_PLUGIN_VERSION,
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<SpringDamper>()}};
}

}  // namespace my

GANGLION_PLUGIN(my::describe)
