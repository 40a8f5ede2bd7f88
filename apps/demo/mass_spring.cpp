#include "demo/mass_spring.hpp"

#include <cmath>
#include <sstream>

#include "robotics/types/joint_state.hpp"
#include "runtime/deterministic_executor.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"

namespace ganglion::demo {

namespace {
std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
}  // namespace

std::string default_config() {
  return GANGLION_CONFIG_DIR "/mass_spring.yaml";
}

SecondOrderSystem system_of(const MassSpringCase& c) {
  return SecondOrderSystem{c.mass, c.stiffness, damping_for_ratio(c.zeta, c.stiffness, c.mass)};
}

std::unique_ptr<Graph> build_mass_spring_graph(const MassSpringCase& c, const std::string& config) {
  const SecondOrderSystem sys = system_of(c);
  const GraphSpec spec =
      load_graph_spec(config, {"plant.mass=" + number(c.mass), "plant.initial_position=[0]",
                               "pd.kp=[" + number(sys.k) + "]", "pd.kd=[" + number(sys.d) + "]",
                               "reference.initial=[0]", "reference.final=[" + number(c.step) + "]",
                               "reference.step_time=0"});
  // The components keep their plugin libraries loaded; the registry may go.
  PluginRegistry registry;
  return build_unfinalized_graph(spec, registry);
}

MassSpringRun run_mass_spring(const MassSpringCase& c, const std::string& config) {
  auto graph = build_mass_spring_graph(c, config);
  const double rate = graph->groups().front().spec.rate_hz;
  const auto ticks = static_cast<std::size_t>(std::ceil(c.duration * rate)) + 1;
  auto tap = graph->tap<JointState>("plant.state", ticks);
  graph->finalize();

  DeterministicExecutor exec(*graph);
  exec.start();
  exec.run_for(static_cast<std::int64_t>(std::llround(c.duration * 1e9)));
  exec.stop();

  MassSpringRun run;
  run.t.reserve(ticks);
  run.x.reserve(ticks);
  Sample<JointState> s;
  while (tap->pop(s)) {
    run.t.push_back(static_cast<double>(s.stamp_ns) * 1e-9);
    run.x.push_back(s.value.q[0]);
  }
  run.measured = measure_step_response(run.t.data(), run.x.data(), run.t.size(), 0.0, c.step, 0.02);
  return run;
}

}  // namespace ganglion::demo
