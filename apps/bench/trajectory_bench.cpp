// Calculation time of the jerk-limited generator, one call at a time, on the
// seeded distribution of issue 7:
//   std::mt19937_64 seeded 42, u = (rng() >> 11) * 2^-53, U(a, b) = a + (b - a) u;
//   per DoF, in this order: vmax, amax, jmax ~ U(0.1, 12); p0 ~ U(-8, 8);
//   v0 = vmax U(-1, 1); a0 = min(amax, sqrt(2 jmax (vmax - |v0|))) U(-1, 1);
//   pf ~ U(-8, 8); vf, af drawn like v0, a0; min limits = -max limits.
// Rest-to-rest draws the same numbers and zeroes v0, a0, vf, af.
// Each benchmark iteration is one calculate() call (validation included) on
// the next problem; the counters report the median, 99th percentile and
// maximum of the individually timed calls, in microseconds.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bench/ratio_reporter.hpp"
#include "robotics/trajectory/jerk_limited_otg.hpp"

namespace {

using namespace ganglion;

constexpr int kProblems = 20000;

std::vector<InputParameter<>> make_problems(int dofs, bool full_state) {
  std::mt19937_64 rng(42);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto U = [&](double a, double b) { return a + (b - a) * u(); };
  std::vector<InputParameter<>> out;
  out.reserve(kProblems);
  for (int k = 0; k < kProblems; ++k) {
    InputParameter<> in(dofs);
    for (int i = 0; i < dofs; ++i) {
      const double vmax = U(0.1, 12), amax = U(0.1, 12), jmax = U(0.1, 12);
      in.max_velocity[i] = vmax;
      in.max_acceleration[i] = amax;
      in.max_jerk[i] = jmax;
      in.current_position[i] = U(-8, 8);
      const double v0 = vmax * U(-1, 1);
      const double a0 = std::min(amax, std::sqrt(2 * jmax * (vmax - std::abs(v0)))) * U(-1, 1);
      in.target_position[i] = U(-8, 8);
      const double vf = vmax * U(-1, 1);
      const double af = std::min(amax, std::sqrt(2 * jmax * (vmax - std::abs(vf)))) * U(-1, 1);
      if (full_state) {
        in.current_velocity[i] = v0;
        in.current_acceleration[i] = a0;
        in.target_velocity[i] = vf;
        in.target_acceleration[i] = af;
      }
    }
    out.push_back(in);
  }
  return out;
}

void otg_calculation(benchmark::State& state, bool full_state) {
  ganglion::bench::pin_this_thread(1);
  const int dofs = static_cast<int>(state.range(0));
  const auto problems = make_problems(dofs, full_state);
  JerkLimitedOtg<> otg;
  Trajectory<> traj;
  std::vector<double> us;
  us.reserve(problems.size());
  std::size_t next = 0;
  std::int64_t errors = 0;
  for (auto _ : state) {
    const InputParameter<>& in = problems[next];
    next = next + 1 == problems.size() ? 0 : next + 1;
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = otg.calculate(in, traj);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(traj);
    if (r != Result::kWorking) ++errors;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::sort(us.begin(), us.end());
  auto pct = [&](double q) {
    return us[std::min(us.size() - 1,
                       static_cast<std::size_t>(q * static_cast<double>(us.size())))];
  };
  state.counters["median_us"] = pct(0.5);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = us.back();
  state.counters["errors"] = static_cast<double>(errors);
}

void otg_full_state(benchmark::State& s) {
  otg_calculation(s, true);
}
void otg_rest_to_rest(benchmark::State& s) {
  otg_calculation(s, false);
}

}  // namespace

BENCHMARK(otg_full_state)
    ->Arg(1)
    ->Arg(3)
    ->Arg(7)
    ->Iterations(kProblems)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(otg_rest_to_rest)
    ->Arg(1)
    ->Arg(3)
    ->Arg(7)
    ->Iterations(kProblems)
    ->Unit(benchmark::kMicrosecond);
