#include "demo/mass_spring.hpp"

#include <cmath>

#include "controllers/pd.hpp"
#include "planners/step.hpp"
#include "robotics/types/joint_state.hpp"
#include "runtime/component_type.hpp"
#include "runtime/deterministic_executor.hpp"
#include "sim/point_mass.hpp"

namespace ganglion::demo {

SecondOrderSystem system_of(const MassSpringCase& c) {
  return SecondOrderSystem{c.mass, c.stiffness, damping_for_ratio(c.zeta, c.stiffness, c.mass)};
}

std::unique_ptr<Graph> build_mass_spring_graph(const MassSpringCase& c) {
  using namespace ganglion::components;
  auto graph = std::make_unique<Graph>();
  graph->add_group({.name = "control", .rate_hz = c.rate_hz});
  const SecondOrderSystem sys = system_of(c);
  instantiate(*graph, component_type<PointMass>(), "plant", "control",
              Params().set("mass", c.mass).set("initial_position", std::vector<double>{0.0}));
  instantiate(*graph, component_type<Pd>(), "pd", "control",
              Params()
                  .set("kp", std::vector<double>{sys.k})
                  .set("kd", std::vector<double>{sys.d}));
  instantiate(*graph, component_type<Step>(), "reference", "control",
              Params()
                  .set("initial", std::vector<double>{0.0})
                  .set("final", std::vector<double>{c.step})
                  .set("step_time", 0.0));
  graph->connect("plant.state", "pd.state");
  graph->connect("reference.reference", "pd.reference");
  graph->connect("pd.effort", "plant.effort");
  return graph;
}

MassSpringRun run_mass_spring(const MassSpringCase& c) {
  auto graph = build_mass_spring_graph(c);
  const auto ticks = static_cast<std::size_t>(std::ceil(c.duration * c.rate_hz)) + 1;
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
