// A controller written outside the ganglion tree: a joint-space virtual
// spring-damper that holds a posture,
//     tau = k (q0 - q) - d qdot,
// with one stiffness k (N*m/rad or N/m) and one damping d for every joint.
#include <vector>

#include "robotics/types/joint_command.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/errors.hpp"
#include "runtime/plugin.hpp"

namespace my {

class SpringDamper final : public ganglion::Component {
 public:
  static constexpr const char* kType = "my.spring_damper";
  static constexpr const char* kDoc = "holds a posture: tau = k (q0 - q) - d qdot";
  static std::vector<ganglion::ParamSpec> param_specs() {
    using ganglion::ParamType;
    return {
        {"stiffness", ParamType::real, 50.0, 0.0, 1e6, "N*m/rad", "k, the same for every joint"},
        {"damping", ParamType::real, 5.0, 0.0, 1e6, "N*m*s/rad", "d, the same for every joint"},
        {"posture", ParamType::real_vector, std::nullopt, -1e3, 1e3, "rad", "q0, one per joint"},
    };
  }

  ganglion::Input<ganglion::JointState> state{this, "state", "measured joint state (n)"};
  ganglion::Output<ganglion::JointEffort> effort{this, "effort", "joint efforts (n)"};

 protected:
  // Configuration time: read and check parameters; may allocate and throw.
  void on_configure(const ganglion::Params& params) override {
    k_ = params.real("stiffness");
    d_ = params.real("damping");
    const auto q0 = params.reals("posture");
    if (q0.empty() || q0.size() > static_cast<std::size_t>(ganglion::kMaxJoints)) {
      throw ganglion::ConfigError("parameter 'posture' must have 1.." +
                                  std::to_string(ganglion::kMaxJoints) + " entries");
    }
    q0_ = Eigen::Map<const Eigen::VectorXd>(q0.data(), static_cast<Eigen::Index>(q0.size()));
  }

  // Real time: no allocation, no locks, no I/O, no exceptions.
  ganglion::UpdateStatus update(const ganglion::Tick&) noexcept override {
    if (!state.has_value()) return ganglion::UpdateStatus::ok;
    const ganglion::JointState& s = state.value();
    if (s.size() != q0_.size()) {
      fault("state size differs from the posture's");
      return ganglion::UpdateStatus::fault;
    }
    effort.value().tau = k_ * (q0_ - s.q) - d_ * s.qdot;
    effort.commit();
    return ganglion::UpdateStatus::ok;
  }

 private:
  double k_ = 0, d_ = 0;
  ganglion::JointVector q0_;  // posture (n), rad
};

ganglion::PluginDescriptor describe() {
  return {"my_controllers",
          "0.1.0",
          ganglion::kRuntimeAbiVersion,
          {ganglion::component_type<SpringDamper>()}};
}

}  // namespace my

GANGLION_PLUGIN(my::describe)
