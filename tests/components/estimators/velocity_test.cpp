// estimators.velocity: ramp response (closed form of the discrete filter and
// the continuous first-order lag), sinusoid gain below and above the cut-off
// against the transfer function, pass-through, faults, zero allocation.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "component_test_util.hpp"
#include "estimators/velocity.hpp"
#include "runtime/errors.hpp"

using namespace ganglion;
using namespace ganglion::test;
using ganglion::components::VelocityEstimator;

namespace {

struct Rig {
  Graph g;
  Source<JointState>* src = nullptr;
  Sink<JointState>* sink = nullptr;

  Rig(double rate_hz, double cutoff_hz) {
    g.add_group({.name = "g", .rate_hz = rate_hz});
    src = &add_plain<Source<JointState>>(g, "src", "g");
    make<VelocityEstimator>(g, "est", "g", Params().set("cutoff_hz", cutoff_hz));
    sink = &add_plain<Sink<JointState>>(g, "sink", "g");
    g.connect("src.out", "est.state");
    g.connect("est.estimate", "sink.in");
    g.finalize();
  }
};

/// Amplitude of the fundamental of y (sampled at times t) at angular
/// frequency w, by least squares on sin and cos over the given records.
double amplitude(const std::vector<double>& t, const std::vector<double>& y, double w) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double s = std::sin(w * t[k]), c = std::cos(w * t[k]);
    ss += s * s;
    cc += c * c;
    sc += s * c;
    ys += y[k] * s;
    yc += y[k] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

}  // namespace

TEST_CASE("ramp: converges to the slope along the first-order lag") {
  const double rate = 1000.0, T = 1e-3, fc = 5.0, tau = 1.0 / (2 * M_PI * fc), v = 0.7;
  const int k_ramp = 100;  // the ramp starts at tick 100 (q = 0 up to and including it)
  Rig rig(rate, fc);
  rig.src->fill = [&](const Tick& t, JointState& s) {
    s.set_zero(2);
    const double dt = std::max(0.0, static_cast<double>(static_cast<int>(t.index) - k_ramp) * T);
    s.q << v * dt, -2.0 * v * dt;
    s.effort << 3.0, 4.0;
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  exec.run_for(1'000'000'000);
  exec.stop();
  REQUIRE(rig.sink->seen.size() == 1000);
  // Discrete closed form (backward Euler): v_j = v (1 - a^j), a = tau / (tau + T),
  // j = ticks since the ramp started. Continuous: v (1 - exp(-j T / tau)); the two
  // differ by at most v x / (2 e) to first order in x = T / tau (a^j = exp(-j ln(1 + x))).
  const double a = tau / (tau + T), x = T / tau;
  const double lag_tol = 1.1 * v * x / (2 * M_E);
  double worst_continuous = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const JointState& y = rig.sink->seen[static_cast<std::size_t>(k)];
    const int j = std::max(0, k - k_ramp);
    const double discrete = v * (1.0 - std::pow(a, j));
    const double continuous = v * (1.0 - std::exp(-j * T / tau));
    CHECK(y.qdot[0] == doctest::Approx(discrete).epsilon(1e-12).scale(1.0));
    CHECK(y.qdot[1] == doctest::Approx(-2.0 * discrete).epsilon(1e-12).scale(1.0));
    worst_continuous = std::max(worst_continuous, std::abs(y.qdot[0] - continuous));
    CHECK(y.q[0] == v * (std::max(0, k - k_ramp) * T));  // q passed through
    CHECK(y.effort[1] == 4.0);
  }
  MESSAGE("max deviation from the continuous lag: " << worst_continuous << " (bound " << lag_tol
                                                    << ")");
  CHECK(worst_continuous < lag_tol);
  CHECK(worst_continuous > 0.1 * lag_tol);  // the bound is not vacuous
  // 900 ms = 28 tau after the start: at the slope.
  CHECK(std::abs(rig.sink->seen.back().qdot[0] - v) < 1e-10);
  CHECK(rig.sink->seen[0].qdot[0] == 0.0);  // first sample: no difference yet
}

TEST_CASE("sinusoid: gain below and above the cut-off matches |H|") {
  const double rate = 10000.0, T = 1e-4, fc = 10.0, tau = 1.0 / (2 * M_PI * fc);
  for (double f : {2.0, 10.0, 50.0}) {
    CAPTURE(f);
    const double w = 2 * M_PI * f, A = 0.3;
    Rig rig(rate, fc);
    rig.src->fill = [&](const Tick& t, JointState& s) {
      s.set_zero(1);
      s.q[0] = A * std::sin(w * t.time());
      return true;
    };
    DeterministicExecutor exec(rig.g);
    exec.start();
    exec.run_for(1'500'000'000);  // 1.5 s; the transient (tau = 16 ms) is gone after 0.5 s
    exec.stop();
    std::vector<double> t, y;
    for (std::size_t k = 0; k < rig.sink->seen.size(); ++k) {
      if (rig.sink->time[k] < 0.5) continue;
      t.push_back(rig.sink->time[k]);
      y.push_back(rig.sink->seen[k].qdot[0]);
    }
    REQUIRE(t.size() == 10000);  // 1 s: whole periods of 2, 10 and 50 Hz
    const double gain = amplitude(t, y, w) / A;
    // Discrete: H(z) = (1 - z^-1) / (tau + T - tau z^-1) at z = exp(j w T).
    const std::complex<double> zi = std::exp(std::complex<double>(0.0, -w * T));
    const double h_discrete = std::abs((1.0 - zi) / (tau + T - tau * zi));
    // Continuous: |H(j w)| = w / sqrt(1 + (w tau)^2). The backward-Euler map
    // s -> (1 - z^-1) / T ~ j w + w^2 T / 2 changes |tau s + 1| by a relative
    // (w^2 tau T / 2) / (1 + (w tau)^2) <= w T / 4 = 0.8% at 50 Hz (0.3% found).
    const double h_continuous = w / std::sqrt(1.0 + w * tau * w * tau);
    MESSAGE("f = " << f << " Hz: gain " << gain << ", discrete " << h_discrete << ", continuous "
                   << h_continuous);
    CHECK(gain == doctest::Approx(h_discrete).epsilon(1e-6));
    CHECK(gain == doctest::Approx(h_continuous).epsilon(w * T / 4));
    if (f == fc) CHECK(gain / w == doctest::Approx(1.0 / std::sqrt(2.0)).epsilon(0.01));  // -3 dB
  }
}

TEST_CASE("the estimate uses the samples' stamps: a slower writer gives the same slope") {
  // Writer every 5th tick of a 1 kHz group: dt = 5 ms between samples.
  Rig rig(1000.0, 1e6);  // cut-off far above: a plain backward difference
  rig.src->fill = [](const Tick& t, JointState& s) {
    if (t.index % 5 != 0) return false;
    s.set_zero(1);
    s.q[0] = 2.5 * t.time();
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  exec.run_for(100'000'000);
  exec.stop();
  REQUIRE(rig.sink->seen.size() == 20);  // stale ticks publish nothing
  CHECK(rig.sink->seen.back().qdot[0] == doctest::Approx(2.5).epsilon(1e-6));
}

TEST_CASE("faults and configuration errors") {
  Rig rig(1000.0, 10.0);
  rig.src->fill = [](const Tick& t, JointState& s) {
    s.set_zero(t.index < 3 ? 2 : 3);
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  const RunStatus st = exec.run_for(10'000'000);
  exec.stop();
  CHECK(st.faulted);
  CHECK(st.fault.find("number of joints") != std::string::npos);
  check_config_error<VelocityEstimator>(Params().set("cutoff_hz", 0.0), "cutoff_hz");
  check_config_error<VelocityEstimator>(Params(), "cutoff_hz");
}

TEST_CASE("no allocation in active ticks") {
  Rig rig(1000.0, 20.0);
  rig.src->fill = [](const Tick& t, JointState& s) {
    s.set_zero(7);
    s.q.setConstant(std::sin(t.time()));
    return true;
  };
  DeterministicExecutor exec(rig.g);
  exec.start();
  check_no_allocation(exec, 10'000'000, 1'000'000'000);
  exec.stop();
}
