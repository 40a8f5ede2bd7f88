// ganglion-demo-mass-spring: the mass-spring-damper (Ogata 2010). A PD controller on a point
// mass, stepped from 0 to 0.1 m, with the damping chosen for zeta = 1
// (critical, d = 2 sqrt(k m)), 0.2 (under-damped) and 2 (over-damped).
// Prints measured overshoot and 2% settling time next to the closed form.
// The graph is configs/mass_spring.yaml, loaded through the plugins.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <vector>

#include "demo/mass_spring.hpp"

int main() {
  using namespace ganglion;
  std::printf(
      "ganglion demo: mass-spring-damper, m = 1 kg, k = 100 N/m, step 0.1 m\n"
      "graph %s through the plugin loader, 1 kHz, deterministic executor\n\n",
      demo::default_config().c_str());
  std::printf("%6s %9s %9s | %10s %10s | %10s %10s %12s %8s\n", "zeta", "kd", "wn", "overshoot",
              "analytic", "ts2% [s]", "analytic", "4/(zeta wn)", "error");
  int failures = 0;
  for (const double zeta : {1.0, 0.2, 2.0}) {
    demo::MassSpringCase c;
    c.zeta = zeta;
    const SecondOrderSystem sys = demo::system_of(c);
    const demo::MassSpringRun run = demo::run_mass_spring(c);
    const double ts = sys.settling_time(0.02);
    const double err = (run.measured.settling_time - ts) / ts;
    failures += std::abs(err) > 0.02 ? 1 : 0;
    // 4 / (zeta wn) is the textbook estimate for the under-damped case only.
    char rule[16] = "-";
    if (zeta < 1.0) std::snprintf(rule, sizeof rule, "%.4f", 4.0 / (zeta * sys.omega_n()));
    std::printf("%6.2f %9.3f %9.3f | %9.2f%% %9.2f%% | %10.4f %10.4f %12s %7.2f%%\n", zeta, sys.d,
                sys.omega_n(), 100.0 * run.measured.overshoot, 100.0 * sys.overshoot(),
                run.measured.settling_time, ts, rule, 100.0 * err);
  }
  std::printf("\nsettling time within 2%% of the closed form: %s\n", failures == 0 ? "yes" : "NO");
  return failures == 0 ? 0 : 1;
}
