#include "robotics/trajectory/profile_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ganglion::trajectory {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Grid resolution of the feasible-duration search over [Tv, Tc].
constexpr int kGrid = 16;

// Relative tolerance on accelerations when choosing the extremal shape.
constexpr double kShapeTol = 1e-9;

void push_transfer(Profile& out, const Transfer& tr) {
  for (int k = 0; k < 3; ++k) out.push(tr.t[k], tr.j[k]);
}

// The mirrored problem: negate states, swap and negate the limits.
AxisLimits mirror(const AxisLimits& l) {
  return AxisLimits{-l.vmin, -l.vmax, -l.amin, -l.amax, l.jmax};
}

// One candidate shape of the unconstrained-velocity maximiser.
struct Shape {
  double a_hi = 0.0, a_lo = 0.0;  // peak and trough accelerations
  double t2 = 0.0, t6 = 0.0;      // plateau lengths at a_hi and a_lo
  double violation = kInf;        // worst constraint violation, in acceleration units
};

// Picks the valid shape (see the file comment of profile_solver.hpp) of the
// three-ramp maximiser of duration T: no plateau (U), plateau at amax (H),
// plateau at amin (L), or both (HL).
Shape maximiser_shape(double T, double a0, double dv, double af, const AxisLimits& l) {
  const double J = l.jmax, amax = l.amax, amin = l.amin;
  Shape best;
  auto consider = [&](double a_hi, double a_lo, double t2, double t6) {
    double viol = 0.0;
    viol = std::max(viol, a0 - a_hi);
    viol = std::max(viol, a_lo - af);
    viol = std::max(viol, a_lo - a_hi);
    viol = std::max(viol, a_hi - amax);
    viol = std::max(viol, amin - a_lo);
    viol = std::max(viol, -t2 * J);
    viol = std::max(viol, -t6 * J);
    if (!(viol < best.violation)) return;  // also rejects NaN
    best = Shape{a_hi, a_lo, t2, t6, viol};
  };
  // U: a_hi - a_lo = S, a_hi + a_lo = Q / S.
  const double S = 0.5 * (J * T + a0 - af);
  if (S > 0.0) {
    const double Q = 0.5 * (2.0 * J * dv + a0 * a0 - af * af);
    const double sum = Q / S;
    consider(0.5 * (sum + S), 0.5 * (sum - S), 0.0, 0.0);
  }
  // H: a_hi = amax held for t2; a_lo^2 - 2 amax a_lo + J (dv - C) = 0.
  {
    const double C = (amax * amax - a0 * a0) / (2.0 * J) + amax * T -
                     amax * (2.0 * amax - a0 + af) / J + (amax * amax + af * af) / (2.0 * J);
    const double disc = amax * amax - J * (dv - C);
    if (disc >= 0.0) {
      const double a_lo = amax - std::sqrt(disc);
      consider(amax, a_lo, T - (2.0 * amax - a0 + af - 2.0 * a_lo) / J, 0.0);
    }
  }
  // L: a_lo = amin held for t6; a_hi^2 - 2 amin a_hi + J (C - dv) = 0.
  {
    const double C = -(a0 * a0 + amin * amin) / (2.0 * J) + amin * T -
                     amin * (af - a0 - 2.0 * amin) / J + (af * af - amin * amin) / (2.0 * J);
    const double disc = amin * amin - J * (C - dv);
    if (disc >= 0.0) {
      const double a_hi = amin + std::sqrt(disc);
      consider(a_hi, amin, 0.0, T - (2.0 * a_hi - a0 - 2.0 * amin + af) / J);
    }
  }
  // HL: t2 + t6 = T - K1 and amax t2 + amin t6 = dv - K2.
  {
    const double K1 = (amax - a0) / J + (amax - amin) / J + (af - amin) / J;
    const double K2 = (amax * amax - a0 * a0) / (2.0 * J) + (amax * amax - amin * amin) / (2.0 * J) +
                      (af * af - amin * amin) / (2.0 * J);
    const double R = T - K1;
    const double t2 = (dv - K2 - amin * R) / (amax - amin);
    consider(amax, amin, t2, R - t2);
  }
  return best;
}

// Bracketed root of a continuous function with F(lo) < 0 <= F(hi) by the
// Illinois variant of regula falsi (bisection when it stalls).
template <typename F>
double bracketed_root(F&& fun, double lo, double hi, double flo, double fhi) {
  int side = 0;
  for (int it = 0; it < 80; ++it) {
    if (hi - lo <= 1e-15 * (1.0 + hi)) break;
    double x = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(x > lo && x < hi) || (it % 4) == 3) x = 0.5 * (lo + hi);
    const double fx = fun(x);
    if (fx >= 0.0) {
      hi = x;
      fhi = fx;
      if (side == 1) flo *= 0.5;
      side = 1;
    } else {
      lo = x;
      flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    }
  }
  return hi;
}

}  // namespace

Transfer velocity_transfer(double v0, double a0, double v1, double a1, double amax, double amin,
                           double jmax) {
  const double J = jmax;
  const double dv = v1 - v0;
  const double dv_direct = 0.5 * (a0 + a1) * std::abs(a1 - a0) / J;
  Transfer tr;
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

bool max_displacement_profile(double T, const AxisState& s, double vf, double af,
                              const AxisLimits& l, Profile& out) {
  const double J = l.jmax;
  const Shape sh = maximiser_shape(T, s.a, vf - s.v, af, l);
  if (!(sh.violation <= kShapeTol * (l.amax - l.amin))) return false;
  const double a_hi = std::clamp(std::max(sh.a_hi, s.a), l.amin, l.amax);
  const double a_lo = std::clamp(std::min(sh.a_lo, af), l.amin, a_hi);
  out.reset(s.p, s.v, s.a);
  out.push((a_hi - s.a) / J, J);
  out.push(sh.t2, 0.0);
  out.push((a_hi - a_lo) / J, -J);
  out.push(sh.t6, 0.0);
  out.push((af - a_lo) / J, J);
  double vlo, vhi;
  out.velocity_range(vlo, vhi);
  if (vhi <= l.vmax + 1e-12 * (1.0 + l.vmax)) return true;

  // The peak exceeds vmax: reach (vmax, 0) in minimum time, cruise, leave late.
  const Transfer up = velocity_transfer(s.v, s.a, l.vmax, 0.0, l.amax, l.amin, J);
  const Transfer down = velocity_transfer(l.vmax, 0.0, vf, af, l.amax, l.amin, J);
  const double cruise = T - up.duration - down.duration;
  if (cruise < -1e-9 * (1.0 + T)) return false;
  out.reset(s.p, s.v, s.a);
  push_transfer(out, up);
  out.push(cruise, 0.0);
  push_transfer(out, down);
  return true;
}

bool min_displacement_profile(double T, const AxisState& s, double vf, double af,
                              const AxisLimits& l, Profile& out) {
  Profile m;
  if (!max_displacement_profile(T, AxisState{-s.p, -s.v, -s.a}, -vf, -af, mirror(l), m)) {
    return false;
  }
  out.reset(s.p, s.v, s.a);
  for (int k = 0; k < m.n; ++k) out.push(m.t[k], -m.j[k]);
  return true;
}

bool FeasibleDurations::contains(double T, double tol) const {
  for (int i = 0; i < count; ++i) {
    if (T >= lo[i] - tol && T <= hi[i] + tol) return true;
  }
  return false;
}

bool feasible_durations(const AxisState& s, const AxisState& target, const AxisLimits& l,
                        FeasibleDurations& out) {
  out.count = 0;
  const double J = l.jmax;
  const double D = target.p - s.p;
  const double Tv = velocity_transfer(s.v, s.a, target.v, target.a, l.amax, l.amin, J).duration;
  const double cap_hi = velocity_transfer(s.v, s.a, l.vmax, 0.0, l.amax, l.amin, J).duration +
                        velocity_transfer(l.vmax, 0.0, target.v, target.a, l.amax, l.amin, J).duration;
  const double cap_lo = velocity_transfer(s.v, s.a, l.vmin, 0.0, l.amax, l.amin, J).duration +
                        velocity_transfer(l.vmin, 0.0, target.v, target.a, l.amax, l.amin, J).duration;
  const double Tc = std::max({Tv, cap_hi, cap_lo});
  const double ptol = 1e-12 * (1.0 + std::abs(D) + std::abs(s.v) * Tc);

  // h(T) >= 0 iff T is feasible; f and g are its two halves.
  Profile prof;
  auto f = [&](double T) {
    if (!max_displacement_profile(T, s, target.v, target.a, l, prof)) return -kInf;
    return prof.p[prof.n] - target.p;
  };
  auto g = [&](double T) {
    if (!min_displacement_profile(T, s, target.v, target.a, l, prof)) return -kInf;
    return target.p - prof.p[prof.n];
  };
  auto h = [&](double T) { return std::min(f(T), g(T)) + ptol; };

  auto open = [&](double T) {
    if (out.count == FeasibleDurations::kMaxIntervals) return;
    out.lo[out.count] = T;
    out.hi[out.count] = kInf;
    ++out.count;
  };
  auto close = [&](double T) {
    if (out.count > 0) out.hi[out.count - 1] = T;
  };

  double t_prev = Tv, h_prev = h(Tv);
  if (h_prev >= 0.0) open(Tv);
  if (Tc > Tv) {
    for (int k = 1; k <= kGrid; ++k) {
      const double t = k == kGrid ? Tc : Tv + (Tc - Tv) * k / kGrid;
      const double ht = h(t);
      if ((h_prev >= 0.0) != (ht >= 0.0)) {
        if (ht >= 0.0) {
          open(bracketed_root(h, t_prev, t, h_prev, ht));
        } else {
          auto neg = [&](double T) { return -h(T); };
          close(bracketed_root(neg, t_prev, t, -h_prev, -ht));
        }
      }
      t_prev = t;
      h_prev = ht;
    }
  }
  // Linear tail: beyond Tc, f grows with slope vmax and g with slope -vmin.
  if (h_prev < 0.0) {
    const double fc = f(Tc), gc = g(Tc);
    double T = Tc;
    if (fc + ptol < 0.0) T = std::max(T, Tc - fc / l.vmax);
    if (gc + ptol < 0.0) T = std::max(T, Tc + gc / l.vmin);
    if (!std::isfinite(T)) return false;
    open(T);
  } else if (out.count == 0) {
    open(Tv);
  }
  out.hi[out.count - 1] = kInf;
  return true;
}

ScalarSample AxisMotion::at(double t) const {
  const ScalarSample u = upper.at(t);
  if (weight == 1.0) return u;
  const ScalarSample d = lower.at(t);
  const double w = weight, r = 1.0 - weight;
  return ScalarSample{w * u.position + r * d.position, w * u.velocity + r * d.velocity,
                      w * u.acceleration + r * d.acceleration, w * u.jerk + r * d.jerk};
}

double fixed_duration_motion(double T, const AxisState& s, const AxisState& target,
                             const AxisLimits& l, AxisMotion& out) {
  if (!max_displacement_profile(T, s, target.v, target.a, l, out.upper) ||
      !min_displacement_profile(T, s, target.v, target.a, l, out.lower)) {
    return kInf;
  }
  const double pu = out.upper.p[out.upper.n], pl = out.lower.p[out.lower.n];
  const double span = pu - pl;
  double w = 1.0;
  if (span > 0.0) w = std::clamp((target.p - pl) / span, 0.0, 1.0);
  out.weight = w;
  const double reached = w * pu + (1.0 - w) * pl;
  return std::abs(reached - target.p);
}

bool velocity_fixed_duration(double T, const AxisState& s, double vf, double af,
                             const AxisLimits& l, Profile& out) {
  const double J = l.jmax;
  const Transfer fastest = velocity_transfer(s.v, s.a, vf, af, l.amax, l.amin, J);
  if (T <= fastest.duration) {
    if (T < fastest.duration * (1.0 - 1e-12) - 1e-12) return false;
    out.reset(s.p, s.v, s.a);
    push_transfer(out, fastest);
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
  return true;
}

}  // namespace ganglion::trajectory
