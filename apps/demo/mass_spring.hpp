#pragma once
/// @file mass_spring.hpp
/// The mass-spring-damper demo (second-order error dynamics; Ogata 2010) as a ganglion graph:
///
///     planners.step --reference--> controllers.pd --effort--> sim.point_mass
///                                      ^                           |
///                                      +----------state------------+
///
/// A PD law with stiffness k and damping d = 2 zeta sqrt(k m) on a point mass
/// m is the second-order error dynamics m e'' + d e' + k e = 0, so the step
/// response can be checked against the closed form. The graph is
/// configs/mass_spring.yaml, loaded through the plugin loader, with the
/// case's gains applied as parameter overrides.

#include <memory>
#include <string>
#include <vector>

#include "robotics/control/second_order.hpp"
#include "runtime/graph.hpp"

namespace ganglion::demo {

/// One case of the demo.
struct MassSpringCase {
  double mass = 1.0;         ///< kg
  double stiffness = 100.0;  ///< kp, N/m
  double zeta = 1.0;         ///< damping ratio; kd = 2 zeta sqrt(k m)
  double step = 0.1;         ///< step of the reference, m
  double duration = 5.0;     ///< simulated time, s
};

/// The demo's config file (configs/mass_spring.yaml of the source tree).
std::string default_config();

/// The closed-loop system a case describes.
SecondOrderSystem system_of(const MassSpringCase& c);

/// Loads `config` with the case's parameters as overrides, loads its
/// plugins and builds the graph; taps and finalize are left to the caller.
std::unique_ptr<Graph> build_mass_spring_graph(const MassSpringCase& c,
                                               const std::string& config = default_config());

/// A recorded run.
struct MassSpringRun {
  std::vector<double> t;  ///< sample times, s
  std::vector<double> x;  ///< mass position, m
  StepMetrics measured;   ///< from the samples
};

/// Runs a case in the deterministic executor, recording the plant state
/// through a telemetry tap.
MassSpringRun run_mass_spring(const MassSpringCase& c,
                              const std::string& config = default_config());

}  // namespace ganglion::demo
