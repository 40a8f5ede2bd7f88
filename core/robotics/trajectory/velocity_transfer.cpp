#include "robotics/math/constants.hpp"
#include "robotics/trajectory/velocity_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ganglion {
namespace {


}  // namespace

Transfer velocity_transfer(double v0, double a0, double v1, double a1, double amax, double amin,
                           double jmax) {
  const double J = jmax;
  const double dv = v1 - v0;
  const double dv_direct = 0.5 * (a0 + a1) * std::abs(a1 - a0) / J;
  Transfer tr;
  // At dv = dv_direct the minimum time jumps (just above it an up-down shape
  // needs a peak beyond |a0|, see velocity_feasible_durations), so a state
  // that is a direct ramp up to rounding must be treated as exactly one:
  // otherwise re-planning at the end of a trajectory would find the jump.
  if (std::abs(dv - dv_direct) <= 1e-10 * (1.0 + std::abs(v0) + std::abs(v1))) {
    tr.t[0] = std::abs(a1 - a0) / J;
    tr.j[0] = a1 >= a0 ? J : -J;
    tr.duration = tr.t[0];
    return tr;
  }
  if (dv >= dv_direct) {
    const double ap = std::sqrt(std::max(0.0, 0.5 * (2.0 * J * dv + a0 * a0 + a1 * a1)));
    if (ap <= amax) {
      tr.t[0] = (ap - a0) / J;
      tr.t[2] = (ap - a1) / J;
    } else {
      tr.t[0] = (amax - a0) / J;
      tr.t[1] = (dv - (2.0 * amax * amax - a0 * a0 - a1 * a1) / (2.0 * J)) / amax;
      tr.t[2] = (amax - a1) / J;
    }
    tr.j[0] = J;
    tr.j[2] = -J;
  } else {
    const double ap = -std::sqrt(std::max(0.0, 0.5 * (a0 * a0 + a1 * a1 - 2.0 * J * dv)));
    if (ap >= amin) {
      tr.t[0] = (a0 - ap) / J;
      tr.t[2] = (a1 - ap) / J;
    } else {
      tr.t[0] = (a0 - amin) / J;
      tr.t[1] = (dv - (a0 * a0 + a1 * a1 - 2.0 * amin * amin) / (2.0 * J)) / amin;
      tr.t[2] = (a1 - amin) / J;
    }
    tr.j[0] = -J;
    tr.j[2] = J;
  }
  for (double& t : tr.t) t = std::max(t, 0.0);
  tr.duration = tr.t[0] + tr.t[1] + tr.t[2];
  return tr;
}

bool FeasibleDurations::contains(double T, double tol) const {
  for (int i = 0; i < count; ++i) {
    if (T >= lo[i] - tol && T <= hi[i] + tol) return true;
  }
  return false;
}

bool velocity_feasible_durations(const AxisState& s, double vf, double af, const AxisLimits& l,
                                 FeasibleDurations& out) {
  // Largest and smallest velocity change in T: two ramps meeting at
  // ap = (a0 + af +- J T) / 2, clipped to a plateau at amax or amin. Both
  // are piecewise quadratic in T, so the durations where they equal dv are
  // closed-form roots; between consecutive roots feasibility is constant.
  const double J = l.jmax, a0 = s.a, dv = vf - s.v;
  const double cap_hi = (2.0 * l.amax - a0 - af) / J;  // ap reaches amax
  const double cap_lo = (a0 + af - 2.0 * l.amin) / J;  // ap reaches amin
  auto dv_max = [&](double T) {
    if (T <= cap_hi) {
      const double ap = 0.5 * (a0 + af + J * T);
      return (2.0 * ap * ap - a0 * a0 - af * af) / (2.0 * J);
    }
    return (2.0 * l.amax * l.amax - a0 * a0 - af * af) / (2.0 * J) + l.amax * (T - cap_hi);
  };
  auto dv_min = [&](double T) {
    if (T <= cap_lo) {
      const double ap = 0.5 * (a0 + af - J * T);
      return (a0 * a0 + af * af - 2.0 * ap * ap) / (2.0 * J);
    }
    return (a0 * a0 + af * af - 2.0 * l.amin * l.amin) / (2.0 * J) + l.amin * (T - cap_lo);
  };
  const double Tv = velocity_transfer(s.v, a0, vf, af, l.amax, l.amin, J).duration;
  const double tol = 1e-10 * (1.0 + std::abs(dv) + (a0 * a0 + af * af) / J);
  auto feasible = [&](double T) { return dv_min(T) - tol <= dv && dv <= dv_max(T) + tol; };

  double b[6];
  int nb = 0;
  auto add = [&](double T) {  // insertion into the sorted breakpoints
    if (!(T > Tv && std::isfinite(T)) || nb == 6) return;
    int k = nb++;
    for (; k > 0 && b[k - 1] > T; --k) b[k] = b[k - 1];
    b[k] = T;
  };
  const double Y = 0.5 * (2.0 * J * dv + a0 * a0 + af * af);  // ap^2 where dv_max = dv
  if (Y >= 0.0) {
    for (double ap : {std::sqrt(Y), -std::sqrt(Y)}) {
      if (ap <= l.amax) add((2.0 * ap - a0 - af) / J);
    }
  }
  add(cap_hi + (dv - (2.0 * l.amax * l.amax - a0 * a0 - af * af) / (2.0 * J)) / l.amax);
  const double X = 0.5 * (a0 * a0 + af * af - 2.0 * J * dv);  // ap^2 where dv_min = dv
  if (X >= 0.0) {
    for (double ap : {std::sqrt(X), -std::sqrt(X)}) {
      if (ap >= l.amin) add((a0 + af - 2.0 * ap) / J);
    }
  }
  add(cap_lo + (dv - (a0 * a0 + af * af - 2.0 * l.amin * l.amin) / (2.0 * J)) / l.amin);

  // Walk the pieces Tv | (Tv, b0) | b0 | (b0, b1) | ... | (b_last, inf).
  out.count = 0;
  bool open = false;
  auto visit = [&](double T, double at) {
    const bool in = feasible(at);
    if (in && !open && out.count < FeasibleDurations::kMaxIntervals) {
      out.lo[out.count] = T;
      out.hi[out.count] = kInf;
      ++out.count;
      open = true;
    } else if (!in && open) {
      out.hi[out.count - 1] = T;
      open = false;
    }
  };
  visit(Tv, Tv);
  double prev = Tv;
  for (int k = 0; k < nb; ++k) {
    if (b[k] > prev) visit(prev, 0.5 * (prev + b[k]));
    visit(b[k], b[k]);
    prev = b[k];
  }
  visit(prev, prev + 1.0 + prev);
  out.guaranteed = out.count > 0 ? out.lo[out.count - 1] : kInf;
  return out.count > 0 && open;
}

bool velocity_fixed_duration(double T, const AxisState& s, double vf, double af,
                             const AxisLimits& l, Profile& out) {
  const double J = l.jmax;
  const Transfer fastest = velocity_transfer(s.v, s.a, vf, af, l.amax, l.amin, J);
  if (T <= fastest.duration) {
    if (T < fastest.duration * (1.0 - 1e-12) - 1e-12) return false;
    out.reset(s.p, s.v, s.a);
    append(out, fastest);
    return true;
  }
  // Ramp from a0 to a_p, hold a_p, ramp to af, filling T. The velocity change
  // dv(a_p) is increasing in a_p (its derivative is the hold time), so bisect.
  const double dv = vf - s.v;
  auto change = [&](double ap, double& hold) {
    const double r1 = std::abs(ap - s.a) / J, r2 = std::abs(af - ap) / J;
    hold = T - r1 - r2;
    return 0.5 * (s.a + ap) * r1 + ap * hold + 0.5 * (ap + af) * r2;
  };
  double lo = std::max(l.amin, 0.5 * (s.a + af - J * T));
  double hi = std::min(l.amax, 0.5 * (s.a + af + J * T));
  double hold = 0.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * (1.0 + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (change(mid, hold) < dv ? lo : hi) = mid;
  }
  const double ap = 0.5 * (lo + hi);
  change(ap, hold);
  out.reset(s.p, s.v, s.a);
  out.push(std::abs(ap - s.a) / J, ap >= s.a ? J : -J);
  out.push(hold, 0.0);
  out.push(std::abs(af - ap) / J, af >= ap ? J : -J);
  // Inside a blocked gap no a_p reaches vf: report it.
  return std::abs(out.v[out.n] - vf) <= 1e-9 * (1.0 + std::abs(vf) + std::abs(s.v));
}

}  // namespace ganglion
