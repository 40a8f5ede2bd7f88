// The YAML graph format: malformed configs each give file:line:column and a
// useful message; composites flatten into scoped names; overrides apply.
#include <doctest/doctest.h>

#include <string>

#include "runtime/deterministic_executor.hpp"
#include "runtime/errors.hpp"
#include "runtime/graph_builder.hpp"
#include "runtime/graph_loader.hpp"

using namespace ganglion;

namespace {

const std::string kConfigs = GANGLION_TEST_CONFIG_DIR;

std::string error_of(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    GraphSpec spec = load_graph_spec(kConfigs + "/" + file, overrides);
    spec.plugin_path.push_back(GANGLION_TEST_PLUGIN_DIR);
    PluginRegistry registry;
    build_graph(spec, registry);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

struct Case {
  const char* file;
  const char* where;    // expected "file:line:column" prefix, relative to the configs dir
  const char* message;  // expected text after it
};

// Each expectation was written from the config file by hand: the line and
// column of the offending token, and what a user needs to be told.
const Case kBad[] = {
    {"bad/syntax.yaml", "bad/syntax.yaml:4:11", "YAML syntax error: end of map flow not found"},
    {"bad/unknown_key.yaml", "bad/unknown_key.yaml:7:1",
     "unknown key 'conections' in the top level (did you mean 'connections'?)"},
    {"bad/duplicate_key.yaml", "bad/duplicate_key.yaml:7:3", "duplicate key 'src' in components"},
    {"bad/wrong_type.yaml", "bad/wrong_type.yaml:9:13",
     "component 'g' (test.gain): parameter 'gain' must be a number, found 'fast'"},
    {"bad/missing_type.yaml", "bad/missing_type.yaml:6:6",
     "component 'g' needs exactly one of 'type' (a component), 'composite'"},
    {"bad/unknown_port.yaml", "bad/unknown_port.yaml:9:5",
     "connection 'src.outt -> sink.in': component 'src' (test.counter) has no port 'outt' (did you "
     "mean 'out'?); its outputs are: out (double)"},
    {"bad/type_mismatch.yaml", "bad/type_mismatch.yaml:9:5",
     "type mismatch: output 'src.out' carries double, input 'pd.state' expects JointState"},
    {"bad/cycle.yaml", "bad/cycle.yaml:9:5", "group 'control': zero-delay cycle g1 -> g2 -> g1"},
    {"bad/bad_include.yaml", "bad/bad_include.yaml:6:18",
     "include 'no_such_arm.yaml': no such file"},
    {"bad/include_cycle_a.yaml", "bad/include_cycle_b.yaml:2:16",
     "include cycle: include_cycle_a.yaml -> include_cycle_b.yaml -> include_cycle_a.yaml"},
    {"bad/bad_expose.yaml", "bad/bad_expose.yaml:11:14",
     "expose 'out': no component 'gg' here (did you mean 'g'?)"},
    {"bad/unexposed.yaml", "bad/unexposed.yaml:9:5",
     "composite 'chain' exposes no port 'input'; it exposes: in, out"},
    {"bad/unknown_type.yaml", "bad/unknown_type.yaml:6:6",
     "unknown component type 'test.gian' (did you mean 'test.gain'"},
    {"bad/out_of_range.yaml", "bad/out_of_range.yaml:7:39",
     "component 'g' (test.gain): parameter 'gain' must be in [-100, 100], found 500"},
    {"bad/unknown_param.yaml", "bad/unknown_param.yaml:8:20",
     "unknown parameter 'gian' (did you mean 'gain'?); its parameters are: gain"},
    {"bad/unknown_thread.yaml", "bad/unknown_thread.yaml:7:8",
     "unknown thread 'contrl' (did you mean 'control'?); threads are: control, planner"},
    {"bad/bad_policy.yaml", "bad/bad_policy.yaml:9:5",
     "queue capacity must be an integer in [1, 16777216], found '0'"},
    {"bad/bad_configure.yaml", "bad/bad_configure.yaml:6:11",
     "component 'serial' (test.bad_configure): configure failed: no hardware on /dev/ttyX"},
    {"bad/missing_version.yaml", "bad/missing_version.yaml:1:1", "missing 'ganglion: 1'"},
    {"bad/bad_rate.yaml", "bad/bad_rate.yaml:3:22", "rate_hz must be in [0.001, 1e6] (a period of at most 1000 s), found -5"},
    {"bad/unknown_section.yaml", "bad/unknown_section.yaml:7:1",
     "unknown key 'recrod' in the top level (did you mean 'record'?)"},
    {"bad/record_port.yaml", "bad/record_port.yaml:9:20",
     "component 'src' (test.counter) has no port 'outt' (did you mean 'out'?)"},
    {"bad/record_key.yaml", "bad/record_key.yaml:9:3",
     "unknown key 'rate_hx' in section 'record' (did you mean 'rate_hz'?)"},
    {"bad/missing_plugin.yaml", "bad/missing_plugin.yaml:2:11",
     "plugin 'ganglion_no_such_plugin': not found"},
};

}  // namespace

TEST_CASE("every malformed config reports file:line:column and what is wrong") {
  for (const Case& c : kBad) {
    CAPTURE(c.file);
    const std::string err = error_of(c.file);
    const std::string where = kConfigs + "/" + c.where + ": ";
    CHECK_MESSAGE(err.rfind(where, 0) == 0, err);
    CHECK_MESSAGE(err.find(c.message) != std::string::npos, err);
  }
}

TEST_CASE("bad --set overrides") {
  CHECK(error_of("good/composite.yaml", {"chain.g2.gain"}) ==
        "--set chain.g2.gain: expected component.param=value");
  CHECK(error_of("good/composite.yaml", {"chian.g2.gain=3"}) ==
        "--set chian.g2.gain=3: override 'chian.g2.gain': no component 'chian.g2' (did you mean "
        "'chain.g2'?)");
  CHECK(error_of("good/composite.yaml", {"chain.g2.gain=[1, 2"})
            .find("--set chain.g2.gain=[1, 2: value '[1, 2' is not valid YAML") == 0);
  CHECK(error_of("good/composite.yaml", {"chain.g2.gian=3"}) ==
        "--set chain.g2.gian=3: component 'chain.g2' (test.gain): unknown parameter 'gian' (did "
        "you mean 'gain'?); its parameters are: gain");
  CHECK(error_of("good/composite.yaml", {"chain.g2.gain=1000"}) ==
        "--set chain.g2.gain=1000: component 'chain.g2' (test.gain): parameter 'gain' must be in "
        "[-100, 100], found 1000");
}

TEST_CASE("composites flatten into scoped names, nested two deep") {
  const GraphSpec spec = load_graph_spec(kConfigs + "/good/composite.yaml");
  std::vector<std::string> names;
  for (const auto& c : spec.components) names.push_back(c.name);
  CHECK(names == std::vector<std::string>{"src", "chain.g1", "chain.g2", "nested.inner.g1",
                                          "nested.inner.g2", "nested.after", "sink"});
  // Threads are inherited from the enclosing composite.
  CHECK(spec.components[1].thread == "control");
  CHECK(spec.components[3].thread == "slow");
  CHECK(spec.components[3].scope == std::vector<std::string>{"nested", "inner"});
  // Exposed ports resolve to inner leaf ports, policies carry over.
  REQUIRE(spec.connections.size() == 6);
  std::vector<std::string> wires;
  for (const auto& c : spec.connections) wires.push_back(c.from + " -> " + c.to);
  CHECK(wires == std::vector<std::string>{
                     "chain.g1.out -> chain.g2.in", "nested.inner.g1.out -> nested.inner.g2.in",
                     "nested.inner.g2.out -> nested.after.in", "src.out -> chain.g1.in",
                     "chain.g2.out -> nested.inner.g1.in", "nested.after.out -> sink.in"});
  CHECK(spec.connections[4].options.policy == ConnectionPolicy::kQueue);
  CHECK(spec.connections[4].options.capacity == 16);
  // `set:` on the include overrides the file's value; the other copy keeps it.
  CHECK(spec.components[2].params.at("gain").scalar == "-1.5");
  CHECK(spec.components[4].params.at("gain").scalar == "3.0");
  CHECK(spec.composites.size() == 3);
}

TEST_CASE("the flattened composite graph runs and computes through every level") {
  GraphSpec spec = load_graph_spec(kConfigs + "/good/composite.yaml", {"nested.after.gain=0.5"});
  spec.plugin_path.push_back(GANGLION_TEST_PLUGIN_DIR);
  PluginRegistry registry;
  auto graph = build_unfinalized_graph(spec, registry);
  auto tap = graph->tap<double>("nested.after.out", 64);
  graph->finalize();
  DeterministicExecutor exec(*graph);
  exec.start();
  exec.run_for(30'000'000);  // 30 ms: 3 slow ticks
  exec.stop();
  // src counts 1, 2, ... at 1 kHz; chain multiplies by 2 and -1.5 (its
  // override): -3 per count. The queue hands the slow thread the oldest
  // sample each tick: counts 1, 2, 3. nested multiplies by 2, 3 and 0.5
  // (the --set override): 3. So -9, -18, -27.
  Sample<double> s;
  std::vector<double> seen;
  while (tap->pop(s)) seen.push_back(s.value);
  CHECK(seen == std::vector<double>{-9.0, -18.0, -27.0});
}
