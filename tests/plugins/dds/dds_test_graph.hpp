#pragma once
// A plant and a controller for the DDS tests: sim.point_mass (n masses,
// m = 1 kg) under controllers.pd (kp 100, kd 20: critically damped), in one
// 1 kHz group.
#include <memory>
#include <string>
#include <vector>

#include "controllers/pd.hpp"
#include "runtime/graph.hpp"
#include "sim/point_mass.hpp"

namespace ganglion::test {

struct PlantGraph {
  Graph graph;
  components::PointMass* plant = nullptr;
  components::Pd* pd = nullptr;

  explicit PlantGraph(int n, double reference_timeout = 0.0) {
    graph.add_group({"control", 1000.0});
    auto p = std::make_unique<components::PointMass>();
    auto c = std::make_unique<components::Pd>();
    plant = p.get();
    pd = c.get();
    graph.add("plant", components::PointMass::kType, std::move(p), "control");
    graph.add("pd", components::Pd::kType, std::move(c), "control");
    Params pp;
    pp.set("initial_position", std::vector<double>(static_cast<std::size_t>(n), 0.0));
    plant->configure(resolve_params(components::PointMass::param_specs(), pp, "plant"));
    Params cp;
    cp.set("kp", std::vector<double>(static_cast<std::size_t>(n), 100.0))
        .set("kd", std::vector<double>(static_cast<std::size_t>(n), 20.0))
        .set("reference_timeout", reference_timeout);
    pd->configure(resolve_params(components::Pd::param_specs(), cp, "pd"));
    graph.connect("plant.state", "pd.state");
    graph.connect("pd.effort", "plant.effort");
  }
};

}  // namespace ganglion::test
