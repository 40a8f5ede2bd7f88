// Graph validation errors (each with its message) and the schedule.
#include <doctest/doctest.h>

#include <memory>

#include "runtime/errors.hpp"
#include "runtime/graph.hpp"
#include "runtime/test_components.hpp"

using namespace ganglion;
using ganglion::test::Counter;
using ganglion::test::Gain;
using ganglion::test::Integrator;
using ganglion::test::Recorder;

namespace {

struct Fixture {
  Graph g;
  Fixture() {
    g.add_group({.name = "fast", .rate_hz = 1000});
    g.add_group({.name = "slow", .rate_hz = 100});
  }
  template <class C>
  C& add(const std::string& name, const std::string& group = "fast") {
    return test::add<C>(g, name, group);
  }
};

std::vector<std::string> order_of(const Graph& g, std::size_t group) {
  std::vector<std::string> names;
  for (const Component* c : g.groups()[group].order) names.push_back(c->name());
  return names;
}

/// A component with an input of another type, for type mismatches.
class BoolSink final : public Component {
 public:
  Input<bool> flag{this, "flag", "a flag"};

 protected:
  UpdateStatus update(const Tick&) noexcept override { return UpdateStatus::kOk; }
};

}  // namespace

TEST_CASE("unknown component, with a suggestion") {
  Fixture f;
  f.add<Counter>("counter");
  f.add<Recorder>("rec");
  CHECK_THROWS_WITH_AS(f.g.connect("countr.out", "rec.in"),
                       "connection 'countr.out -> rec.in': no component 'countr' (did you mean "
                       "'counter'?)",
                       GraphError);
}

TEST_CASE("unknown port lists the ports of that direction") {
  Fixture f;
  f.add<Counter>("counter");
  f.add<Gain>("gain");
  CHECK_THROWS_WITH_AS(f.g.connect("counter.out", "gain.inn"),
                       "connection 'counter.out -> gain.inn': component 'gain' (test.gain) has no "
                       "port 'inn' (did you mean 'in'?); its inputs are: in (double)",
                       GraphError);
}

TEST_CASE("malformed endpoint") {
  Fixture f;
  f.add<Counter>("counter");
  CHECK_THROWS_WITH_AS(f.g.connect("counter", "x.in"),
                       "connection 'counter -> x.in': 'counter' must be 'component.port'",
                       GraphError);
}

TEST_CASE("direction mismatch") {
  Fixture f;
  f.add<Gain>("a");
  f.add<Gain>("b");
  CHECK_THROWS_WITH_AS(f.g.connect("a.in", "b.in"),
                       "connection 'a.in -> b.in': 'a.in' is an input, expected an output on the "
                       "left of '->'",
                       GraphError);
}

TEST_CASE("type mismatch names both ports and both types") {
  Fixture f;
  f.add<Counter>("counter");
  f.add<BoolSink>("sink");
  CHECK_THROWS_WITH_AS(f.g.connect("counter.out", "sink.flag"),
                       "connection 'counter.out -> sink.flag': type mismatch: output "
                       "'counter.out' carries double, input 'sink.flag' expects bool",
                       GraphError);
}

TEST_CASE("an input takes one connection") {
  Fixture f;
  f.add<Counter>("a");
  f.add<Counter>("b");
  f.add<Recorder>("rec");
  f.g.connect("a.out", "rec.in");
  CHECK_THROWS_WITH_AS(f.g.connect("b.out", "rec.in"),
                       "connection 'b.out -> rec.in': input 'rec.in' is already fed by 'a.out'; "
                       "an input takes one connection",
                       GraphError);
}

TEST_CASE("delay across groups and empty queues are refused") {
  Fixture f;
  f.add<Counter>("a", "fast");
  f.add<Recorder>("rec", "slow");
  CHECK_THROWS_WITH_AS(f.g.connect("a.out", "rec.in", {ConnectionPolicy::kDelay}),
                       "connection 'a.out -> rec.in': delay connects components of one group; "
                       "'fast' and 'slow' differ (across groups use latest or queue)",
                       GraphError);
  CHECK_THROWS_WITH_AS(f.g.connect("a.out", "rec.in", {ConnectionPolicy::kQueue, 0}),
                       "connection 'a.out -> rec.in': queue capacity must be >= 1, found 0",
                       GraphError);
}

TEST_CASE("unconnected required input") {
  Fixture f;
  f.add<Gain>("gain");
  CHECK_THROWS_WITH_AS(f.g.finalize(),
                       "component 'gain' (test.gain): required input 'in' (double) is not "
                       "connected",
                       GraphError);
}

TEST_CASE("unknown group, duplicate names, bad rates") {
  Fixture f;
  CHECK_THROWS_WITH_AS(f.g.add("x", "test.counter", std::make_unique<Counter>(), "fsat"),
                       "component 'x' (test.counter): unknown group 'fsat' (did you mean 'fast'?); "
                       "groups are: fast, slow",
                       GraphError);
  f.add<Counter>("x");
  CHECK_THROWS_WITH_AS(f.g.add("x", "test.counter", std::make_unique<Counter>(), "fast"),
                       "graph: two components are named 'x'", GraphError);
  CHECK_THROWS_WITH_AS(f.g.add_group({.name = "fast", .rate_hz = 10}),
                       "graph: two groups are named 'fast'", GraphError);
  CHECK_THROWS_AS(f.g.add_group({.name = "bad", .rate_hz = 0}), GraphError);
  CHECK_THROWS_AS(f.g.add_group({.name = "bad", .rate_hz = 10, .priority = 120}), GraphError);
}

TEST_CASE("zero-delay cycle is named, component by component") {
  Fixture f;
  f.add<Gain>("a");
  f.add<Gain>("b");
  f.add<Gain>("c");
  f.g.connect("a.out", "b.in");
  f.g.connect("b.out", "c.in");
  f.g.connect("c.out", "a.in");
  CHECK_THROWS_WITH_AS(f.g.finalize(),
                       "group 'fast': zero-delay cycle a -> b -> c -> a (break it with a 'delay' "
                       "connection, or declare an input without feedthrough)",
                       GraphError);
}

TEST_CASE("a delay connection breaks the cycle") {
  Fixture f;
  f.add<Gain>("a");
  f.add<Gain>("b");
  f.g.connect("a.out", "b.in");
  f.g.connect("b.out", "a.in", {ConnectionPolicy::kDelay});
  f.g.finalize();
  CHECK(order_of(f.g, 0) == std::vector<std::string>{"a", "b"});
}

TEST_CASE("an input without feedthrough breaks the cycle and imposes no order") {
  Fixture f;
  f.add<Gain>("ctrl");  // added first, but must run after the plant
  f.add<Integrator>("plant");
  f.g.connect("plant.out", "ctrl.in");
  f.g.connect("ctrl.out", "plant.in");
  f.g.finalize();
  CHECK(order_of(f.g, 0) == std::vector<std::string>{"plant", "ctrl"});
}

TEST_CASE("order is topological, ties broken by insertion order, per group") {
  Fixture f;
  f.add<Gain>("d");
  f.add<Counter>("src");
  f.add<Gain>("b");
  f.add<Gain>("c");
  f.add<Recorder>("slow_rec", "slow");
  f.add<Recorder>("e");
  f.g.connect("src.out", "b.in");
  f.g.connect("b.out", "d.in");
  f.g.connect("src.out", "c.in");
  f.g.connect("c.out", "e.in");
  f.g.connect("d.out", "slow_rec.in");  // across groups: no ordering
  f.g.finalize();
  CHECK(order_of(f.g, 0) == std::vector<std::string>{"src", "b", "d", "c", "e"});
  CHECK(order_of(f.g, 1) == std::vector<std::string>{"slow_rec"});
  CHECK(f.g.connections()[4].kind == ChannelKind::kLatest);
  CHECK(f.g.connections()[0].kind == ChannelKind::kDirect);
}

TEST_CASE("period is integer nanoseconds") {
  CHECK(period_ns({.name = "g", .rate_hz = 1000}) == 1000000);
  CHECK(period_ns({.name = "g", .rate_hz = 3}) == 333333333);
}
