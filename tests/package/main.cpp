// Builds a two-component graph from the installed headers and libraries
// and runs it deterministically; exits non-zero if the result is wrong.
#include <cstdio>
#include <memory>

#include "robotics/types/joint_state.hpp"
#include "runtime/deterministic_executor.hpp"
#include "runtime/graph.hpp"
#include "runtime/version.hpp"

namespace {
class Source final : public ganglion::Component {
 public:
  ganglion::Output<ganglion::JointState> out{this, "out", "a growing state"};

 protected:
  ganglion::UpdateStatus update(const ganglion::Tick& tick) noexcept override {
    ganglion::JointState& s = out.value();
    s.set_zero(7);
    s.q.setConstant(tick.time());
    out.commit();
    return ganglion::UpdateStatus::kOk;
  }
};
class Sink final : public ganglion::Component {
 public:
  ganglion::Input<ganglion::JointState> in{this, "in", "the state"};
  double last = -1.0;

 protected:
  ganglion::UpdateStatus update(const ganglion::Tick&) noexcept override {
    last = in.value().q[6];
    return ganglion::UpdateStatus::kOk;
  }
};
}  // namespace

int main() {
  ganglion::Graph g;
  g.add_group({.name = "control", .rate_hz = 1000});
  g.add("src", "consumer.source", std::make_unique<Source>(), "control").configure({});
  auto& sink =
      static_cast<Sink&>(g.add("sink", "consumer.sink", std::make_unique<Sink>(), "control"));
  sink.configure({});
  g.connect("src.out", "sink.in");
  g.finalize();
  ganglion::DeterministicExecutor exec(g);
  exec.start();
  exec.run_for(10'000'000);
  exec.stop();
  const bool ok = sink.last > 0.0089 && sink.last < 0.0091 &&
                  ganglion::runtime_abi_version() == ganglion::kRuntimeAbiVersion;
  std::printf("consumer of ganglion %s: %s\n", ganglion::runtime_version(), ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
