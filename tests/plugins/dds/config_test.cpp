// configs/dds_point_mass.yaml through the loader, the plugins and the `dds`
// service, driven as `ganglion run --deterministic` drives it, so that the
// demo config never rots. (It publishes on the demo's domain 0, on loopback:
// nobody is subscribed there in CI.)
#include <doctest/doctest.h>

#include <string>

#include "bridge.hpp"
#include "runtime/deterministic_executor.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"
#include "runtime/plugin_registry.hpp"
#include "runtime/run_view.hpp"

using namespace ganglion;

TEST_CASE("the DDS demo config builds its service and runs deterministically") {
  const GraphSpec spec = load_graph_spec(std::string(GANGLION_CONFIG_DIR) + "/dds_point_mass.yaml");
  PluginRegistry registry;
  const auto graph = build_unfinalized_graph(spec, registry);
  REQUIRE(graph->services().size() == 1);
  auto* bridge = dynamic_cast<dds::Bridge*>(graph->services()[0].get());
  REQUIRE(bridge != nullptr);
  CHECK(bridge->config().topic_name("joint_setpoint") == "rt/demo/joint_setpoint");
  REQUIRE(bridge->config().subscribe.size() == 1);
  CHECK(bridge->config().subscribe[0].bounds.n == 7);
  graph->finalize();
  DeterministicExecutor exec(*graph);
  DeterministicRunView view(exec, *graph);
  exec.start();
  bridge->start(view);
  for (int slice = 0; slice < 4; ++slice) {
    exec.run_for(250'000'000);
    bridge->poll();
  }
  exec.stop();
  bridge->stop();
  CHECK(bridge->published(0) == 100);  // 100 Hz of a 1 kHz port for 1 s
  CHECK(bridge->published(1) == 10);   // 10 Hz
  CHECK(bridge->report().empty());
}
