// ganglion-bench-latency: wake-up latency of ganglion's real-time executor
// against cyclictest, the floor of this machine, measured in one invocation.
//
// For each repeat, first cyclictest runs two SCHED_FIFO threads shaped like
// ganglion's groups (250 us at priority P on CPU 0, 1000 us at priority P-1 on
// CPU 1), then ganglion runs a graph with the same two groups for the same
// time: a 4 kHz group with a calibrated 20 us load, and a 1 kHz group with
// a 7-DoF plant, a PD law and a calibrated 100 us load. Both report latency
// = actual wake-up minus scheduled release.
//
//   ganglion-bench-latency [--seconds S] [--repeats R] [--priority P]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "controllers/pd.hpp"
#include "runtime/component_type.hpp"
#include "runtime/realtime_executor.hpp"
#include "sim/point_mass.hpp"

namespace {

using namespace ganglion;

/// Spins for `busy_us` microseconds per tick: a calibrated, allocation-free load.
class Busy final : public Component {
 public:
  static constexpr const char* kType = "bench.busy";
  static constexpr const char* kDoc = "spins for busy_us per tick";
  static std::vector<ParamSpec> param_specs() {
    return {param::real("busy_us", 10.0).range(0.0, 1e6).unit("us").doc("load per tick")};
  }

 protected:
  void on_configure(const Params& p) override {
    busy_ns_ = static_cast<std::int64_t>(p.real("busy_us") * 1e3);
  }
  UpdateStatus update(const Tick&) noexcept override {
    timespec t0, t;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    do {
      clock_gettime(CLOCK_MONOTONIC, &t);
    } while ((t.tv_sec - t0.tv_sec) * 1'000'000'000 + (t.tv_nsec - t0.tv_nsec) < busy_ns_);
    return UpdateStatus::kOk;
  }

 private:
  std::int64_t busy_ns_ = 0;
};

struct Percentiles {
  double p50 = 0, p99 = 0, p999 = 0, max = 0;  // us
};

// Percentiles from a histogram of 1 us bins (cyclictest's), overflow counted as max.
Percentiles from_bins(const std::vector<std::uint64_t>& bins, std::uint64_t overflow,
                      double max_us) {
  std::uint64_t total = overflow;
  for (auto c : bins) total += c;
  Percentiles p;
  auto at = [&](double q) {
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(total - 1)) + 1;
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      seen += bins[i];
      if (seen >= rank) return static_cast<double>(i);
    }
    return max_us;
  };
  if (total == 0) return p;
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.p999 = at(0.999);
  p.max = max_us;
  return p;
}

// Runs cyclictest with two threads; returns per-thread percentiles (thread 0: 250 us).
bool run_cyclictest(int seconds, int priority, Percentiles out[2]) {
  char cmd[256];
  std::snprintf(cmd, sizeof cmd,
                "cyclictest -m -q -t 2 -p %d -i 250 -d 750 -a 0-1 -D %d -h 5000 2>/dev/null",
                priority, seconds);
  std::FILE* f = popen(cmd, "r");
  if (f == nullptr) return false;
  std::vector<std::uint64_t> bins[2];
  std::uint64_t overflow[2] = {0, 0};
  double max_us[2] = {0, 0};
  char line[512];
  while (std::fgets(line, sizeof line, f) != nullptr) {
    unsigned long long bin = 0, c0 = 0, c1 = 0;
    if (line[0] != '#' && std::sscanf(line, "%llu %llu %llu", &bin, &c0, &c1) == 3) {
      bins[0].push_back(c0);
      bins[1].push_back(c1);
    } else if (std::strncmp(line, "# Max Latencies:", 16) == 0) {
      std::sscanf(line + 16, "%lf %lf", &max_us[0], &max_us[1]);
    } else if (std::strncmp(line, "# Histogram Overflows:", 22) == 0) {
      unsigned long long o0 = 0, o1 = 0;
      std::sscanf(line + 22, "%llu %llu", &o0, &o1);
      overflow[0] = o0;
      overflow[1] = o1;
    }
  }
  const int rc = pclose(f);
  if (rc != 0 || bins[0].empty()) return false;
  for (int i = 0; i < 2; ++i) out[i] = from_bins(bins[i], overflow[i], max_us[i]);
  return true;
}

bool run_ganglion(int seconds, int priority, Percentiles out[2], std::vector<std::string>& warnings,
                  std::uint64_t overruns[2]) {
  Graph g;
  g.add_group({.name = "fast_4khz", .rate_hz = 4000, .priority = priority, .cpu = 0});
  g.add_group({.name = "control_1khz", .rate_hz = 1000, .priority = priority - 1, .cpu = 1});
  const std::vector<double> zeros(7, 0.0), gains(7, 100.0), damping(7, 20.0);
  instantiate(g, component_type<Busy>(), "load4k", "fast_4khz", Params().set("busy_us", 20.0));
  instantiate(g, component_type<components::PointMass>(), "plant", "control_1khz",
              Params().set("initial_position", zeros));
  instantiate(g, component_type<components::Pd>(), "pd", "control_1khz",
              Params().set("kp", gains).set("kd", damping));
  instantiate(g, component_type<Busy>(), "load1k", "control_1khz", Params().set("busy_us", 100.0));
  g.connect("plant.state", "pd.state");
  g.connect("pd.effort", "plant.effort");
  g.finalize();
  RealtimeExecutor exec(g);
  exec.start();
  warnings = exec.warnings();
  timespec ts{seconds, 0};
  nanosleep(&ts, nullptr);
  exec.stop();
  for (int i = 0; i < 2; ++i) {
    const auto& h = exec.statistics()[static_cast<std::size_t>(i)]->wakeup_latency;
    out[i] = {h.percentile(0.5) * 1e-3, h.percentile(0.99) * 1e-3, h.percentile(0.999) * 1e-3,
              h.max() * 1e-3};
    overruns[i] = exec.statistics()[static_cast<std::size_t>(i)]->overruns.load();
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int seconds = 10, repeats = 1, priority = 80;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--priority")) priority = std::atoi(argv[i + 1]);
  }
  if (seconds < 1 || repeats < 1 || priority < 2 || priority > 99) {
    std::fprintf(stderr,
                 "usage: ganglion-bench-latency [--seconds S>=1] [--repeats R>=1] "
                 "[--priority 2..99]\n");
    return 2;
  }
  std::printf(
      "wake-up latency, us: cyclictest vs ganglion, %d s each, SCHED_FIFO %d/%d, CPUs 0/1\n",
      seconds, priority, priority - 1);
  std::printf("%-6s %-13s | %-29s | %-29s | %s\n", "run", "group", "cyclictest p50 p99 p99.9 max",
              "ganglion p50 p99 p99.9 max", "p99 diff  overruns");
  const char* names[2] = {"4 kHz", "1 kHz"};
  bool ok = true;
  for (int r = 0; r < repeats; ++r) {
    Percentiles cyc[2], gan[2];
    std::uint64_t overruns[2] = {0, 0};
    if (!run_cyclictest(seconds, priority, cyc)) {
      std::fprintf(stderr, "cyclictest failed (is rt-tests installed? SCHED_FIFO allowed?)\n");
      return 1;
    }
    std::vector<std::string> warnings;
    run_ganglion(seconds, priority, gan, warnings, overruns);
    for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
    for (int i = 0; i < 2; ++i) {
      const double diff = gan[i].p99 - cyc[i].p99;
      ok = ok && diff <= 10.0;
      std::printf(
          "%-6d %-13s | %6.0f %6.0f %6.0f %7.0f  | %6.1f %6.1f %6.1f %7.1f  | %+7.1f %8llu\n",
          r + 1, names[i], cyc[i].p50, cyc[i].p99, cyc[i].p999, cyc[i].max, gan[i].p50, gan[i].p99,
          gan[i].p999, gan[i].max, diff, static_cast<unsigned long long>(overruns[i]));
    }
  }
  std::printf("goal: ganglion p99 within 10 us of cyclictest: %s\n", ok ? "met" : "not met");
  return 0;
}
