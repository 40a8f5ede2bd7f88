#pragma once
// Shared helpers for the jerk-limited generator suites: the benchmark's
// seeded problem distribution and a dense-sampling checker that knows
// nothing of the generator's internals.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "robotics/trajectory/jerk_limited_otg.hpp"

namespace otg_test {

using namespace ganglion;

// u = (rng() >> 11) * 2^-53, U(a, b) = a + (b - a) u (issue 7's distribution).
struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double u() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
  double U(double a, double b) { return a + (b - a) * u(); }
};

// Fills `in` with one problem of the benchmark distribution (full state, or
// rest-to-rest), symmetric limits unless `asymmetric`.
template <int N>
void random_problem(Rng& r, int n, InputParameter<N>& in, bool full_state = true,
                    bool asymmetric = false) {
  in.resize(n);
  typename InputParameter<N>::Vector vmin(n), amin(n);
  for (int i = 0; i < n; ++i) {
    const double vmax = r.U(0.1, 12), amax = r.U(0.1, 12), jmax = r.U(0.1, 12);
    in.max_velocity[i] = vmax;
    in.max_acceleration[i] = amax;
    in.max_jerk[i] = jmax;
    vmin[i] = asymmetric ? -r.U(0.1, 12) : -vmax;
    amin[i] = asymmetric ? -r.U(0.1, 12) : -amax;
    // Asymmetric: v in [vmin, vmax], a within what keeps the velocity limits
    // avoidable (braking after the start, approaching before the target).
    auto draw_va = [&](double& v, double& a, bool is_target) {
      v = r.U(vmin[i], vmax);
      const double room_up = std::sqrt(2 * jmax * (vmax - v));
      const double room_dn = std::sqrt(2 * jmax * (v - vmin[i]));
      const double up = std::min(amax, is_target ? room_dn : room_up);
      const double dn = std::min(-amin[i], is_target ? room_up : room_dn);
      const double w = r.U(-1, 1);
      a = w >= 0 ? w * up : w * dn;
    };
    if (!asymmetric) {
      in.current_position[i] = r.U(-8, 8);
      double v = full_state ? vmax * r.U(-1, 1) : 0.0;
      double a = full_state
                     ? std::min(amax, std::sqrt(2 * jmax * (vmax - std::abs(v)))) * r.U(-1, 1)
                     : 0.0;
      in.current_velocity[i] = v;
      in.current_acceleration[i] = a;
      in.target_position[i] = r.U(-8, 8);
      v = full_state ? vmax * r.U(-1, 1) : 0.0;
      a = full_state ? std::min(amax, std::sqrt(2 * jmax * (vmax - std::abs(v)))) * r.U(-1, 1)
                     : 0.0;
      in.target_velocity[i] = v;
      in.target_acceleration[i] = a;
    } else {
      in.current_position[i] = r.U(-8, 8);
      draw_va(in.current_velocity[i], in.current_acceleration[i], false);
      in.target_position[i] = r.U(-8, 8);
      draw_va(in.target_velocity[i], in.target_acceleration[i], true);
    }
  }
  if (asymmetric) {
    in.min_velocity = vmin;
    in.min_acceleration = amin;
  }
}

struct CheckStats {
  double worst_position = 0, worst_state = 0, worst_limit = 0;
};

// Samples the trajectory densely and checks limits, the start state and the
// final state of every DoF at the common duration.
template <int N>
void check_trajectory(const InputParameter<N>& in, const Trajectory<N>& traj, int samples,
                      CheckStats& st, bool position_target = true) {
  const int n = in.dofs();
  const double T = traj.duration();
  typename InputParameter<N>::Vector p, v, a, j;
  for (int i = 0; i < n; ++i) {
    const double vmax = in.max_velocity[i], amax = in.max_acceleration[i], jmax = in.max_jerk[i];
    const double vmin = in.min_velocity ? (*in.min_velocity)[i] : -vmax;
    const double amin = in.min_acceleration ? (*in.min_acceleration)[i] : -amax;
    for (int k = 0; k <= samples; ++k) {
      const ScalarSample s = traj.at_time(i, T * k / samples);
      const double viol = std::max({s.velocity - vmax, vmin - s.velocity, s.acceleration - amax,
                                    amin - s.acceleration, std::abs(s.jerk) - jmax});
      st.worst_limit = std::max(st.worst_limit, viol);
    }
  }
  traj.at_time(0.0, p, v, a);
  for (int i = 0; i < n; ++i) {
    st.worst_state = std::max({st.worst_state, std::abs(p[i] - in.current_position[i]),
                               std::abs(v[i] - in.current_velocity[i]),
                               std::abs(a[i] - in.current_acceleration[i])});
  }
  traj.at_time(T, p, v, a);
  for (int i = 0; i < n; ++i) {
    if (position_target) {
      st.worst_position = std::max(st.worst_position, std::abs(p[i] - in.target_position[i]));
    }
    st.worst_state = std::max({st.worst_state, std::abs(v[i] - in.target_velocity[i]),
                               std::abs(a[i] - in.target_acceleration[i])});
  }
}

}  // namespace otg_test
