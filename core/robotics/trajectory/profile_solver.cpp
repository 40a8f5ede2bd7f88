#include "robotics/math/constants.hpp"
#include "robotics/trajectory/profile_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

// The method of profile_solver.hpp in two steps: first the extremal profiles
// of one duration T (maximiser_shape, max_profile; the minimiser is the
// maximiser of the mirrored problem), then the search over T for the
// durations whose extremal profiles bracket the target (DurationProblem, the
// grid walk, feasible_durations, minimum_duration_search).

namespace ganglion {
namespace {


// Relative tolerance on accelerations when choosing the extremal shape.
constexpr double kShapeTol = 1e-8;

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
    if (best.violation <= 0.0) return best;  // the valid shape is unique
  }
  // H: a_hi = amax held for t2; a_lo^2 - 2 amax a_lo + J (dv - C) = 0.
  {
    const double C = (amax * amax - a0 * a0) / (2.0 * J) + amax * T -
                     amax * (2.0 * amax - a0 + af) / J + (amax * amax + af * af) / (2.0 * J);
    const double disc = amax * amax - J * (dv - C);
    if (disc >= 0.0) {
      const double a_lo = amax - std::sqrt(disc);
      consider(amax, a_lo, T - (2.0 * amax - a0 + af - 2.0 * a_lo) / J, 0.0);
      if (best.violation <= 0.0) return best;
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
      if (best.violation <= 0.0) return best;
    }
  }
  // HL: t2 + t6 = T - K1 and amax t2 + amin t6 = dv - K2.
  {
    const double K1 = (amax - a0) / J + (amax - amin) / J + (af - amin) / J;
    const double K2 = (amax * amax - a0 * a0) / (2.0 * J) +
                      (amax * amax - amin * amin) / (2.0 * J) + (af * af - amin * amin) / (2.0 * J);
    const double R = T - K1;
    const double t2 = (dv - K2 - amin * R) / (amax - amin);
    consider(amax, amin, t2, R - t2);
  }
  return best;
}

// A maximiser problem with its duration-independent transfers precomputed.
struct MaxContext {
  AxisState s;
  double vf, af;
  AxisLimits l;
  Transfer fastest;  // (v0, a0) -> (vf, af): the minimum transfer
  Transfer up;       // (v0, a0) -> (vmax, 0)
  Transfer down;     // (vmax, 0) -> (vf, af)
  MaxContext(const AxisState& s_, double vf_, double af_, const AxisLimits& l_)
      : s(s_),
        vf(vf_),
        af(af_),
        l(l_),
        fastest(velocity_transfer(s.v, s.a, vf, af, l.amax, l.amin, l.jmax)),
        up(velocity_transfer(s.v, s.a, l.vmax, 0.0, l.amax, l.amin, l.jmax)),
        down(velocity_transfer(l.vmax, 0.0, vf, af, l.amax, l.amin, l.jmax)) {}
  // The mirror image: negated states, swapped and negated limits.
  static MaxContext mirrored(const AxisState& s, double vf, double af, const AxisLimits& l) {
    return MaxContext(AxisState{-s.p, -s.v, -s.a}, -vf, -af, mirror(l));
  }
};

bool max_profile(const MaxContext& c, double T, Profile& out) {
  const AxisState& s = c.s;
  const AxisLimits& l = c.l;
  const double J = l.jmax, af = c.af;
  // At the minimum transfer time the profile is unique: the transfer itself
  // (the three-ramp formulas degenerate there, S -> 0).
  if (T <= c.fastest.duration * (1.0 + 1e-9) + 1e-9) {
    if (T < c.fastest.duration * (1.0 - 1e-9) - 1e-9) return false;
    // Just above the transfer time, a profile of exactly T (any one: the
    // extremal positions differ by O(amax dT^2) there), so that the end
    // position is not off by vf dT. A re-planned DoF that follows its
    // minimum transfer sits exactly here at the end of its motion.
    if (T > c.fastest.duration && velocity_fixed_duration(T, s, c.vf, af, l, out)) return true;
    out.reset(s.p, s.v, s.a);
    append(out, c.fastest);
    return true;
  }
  const Shape sh = maximiser_shape(T, s.a, c.vf - s.v, af, l);
  if (!(sh.violation <= kShapeTol * (l.amax - l.amin))) return false;
  const double a_hi = std::clamp(std::max(sh.a_hi, s.a), l.amin, l.amax);
  const double a_lo = std::clamp(std::min(sh.a_lo, af), l.amin, a_hi);
  out.reset(s.p, s.v, s.a);
  out.push((a_hi - s.a) / J, J);
  out.push(sh.t2, 0.0);
  out.push((a_hi - a_lo) / J, -J);
  out.push(sh.t6, 0.0);
  out.push((af - a_lo) / J, J);
  // The velocity peak is where the falling ramp (segment 2) crosses a = 0.
  double vhi = std::max(out.v[0], out.v[out.n]);
  if (a_hi > 0.0 && a_lo < 0.0) vhi = std::max(vhi, out.v[2] + 0.5 * a_hi * a_hi / J);
  if (vhi <= l.vmax + 1e-12 * (1.0 + l.vmax)) return true;

  // The peak exceeds vmax: reach (vmax, 0) in minimum time, cruise, leave late.
  const double cruise = T - c.up.duration - c.down.duration;
  if (cruise < -1e-9 * (1.0 + T)) return false;
  out.reset(s.p, s.v, s.a);
  append(out, c.up);
  out.push(cruise, 0.0);
  append(out, c.down);
  return true;
}

}  // namespace

bool max_displacement_profile(double T, const AxisState& s, double vf, double af,
                              const AxisLimits& l, Profile& out) {
  return max_profile(MaxContext(s, vf, af, l), T, out);
}

bool min_displacement_profile(double T, const AxisState& s, double vf, double af,
                              const AxisLimits& l, Profile& out) {
  Profile m;
  if (!max_profile(MaxContext::mirrored(s, vf, af, l), T, m)) return false;
  out.reset(s.p, s.v, s.a);
  for (int k = 0; k < m.n; ++k) out.push(m.t[k], -m.j[k]);
  return true;
}

namespace {

// Grid resolution of the feasible-duration search over [Tv, Tc].
constexpr int kGrid = 24;

// Grid over [a, end]: kLocal points over 1.5 times the problem's own time
// scale tau (where the narrow features of f and g live when the limits are
// far away), then the rest up to end, each part quadratically denser
// towards its start.
// Writes times[0..m] (times[0] = a, times[m] = end) and returns m.
constexpr int kLocal = 12;
int fill_grid(double a, double end, double tau, double* times) {
  times[0] = a;
  if (!(end > a)) return 0;
  int m = 0;
  const double local_end = a + 1.5 * tau;
  if (local_end < end) {
    for (int k = 1; k <= kLocal; ++k) {
      const double x = static_cast<double>(k) / kLocal;
      times[++m] = a + (local_end - a) * x * x;
    }
  }
  const double from = times[m];
  const int rest = kGrid - m;
  for (int k = 1; k <= rest; ++k) {
    const double x = static_cast<double>(k) / rest;
    times[++m] = k == rest ? end : from + (end - from) * x * x;
  }
  return m;
}

// The problem's own time scale, s: what the jerk alone needs to cover the
// distance, cancel the velocities and the accelerations.
double time_scale(const AxisState& s, const AxisState& t, const AxisLimits& l) {
  const double J = l.jmax;
  return std::cbrt(std::abs(t.p - s.p) / J) + std::sqrt((std::abs(s.v) + std::abs(t.v)) / J) +
         (std::abs(s.a) + std::abs(t.a)) / J;
}

// One DoF's position problem as the duration search sees it (file comment
// of profile_solver.hpp): the maximiser and the mirrored maximiser with
// their transfers computed once, and the two functions whose non-negative
// sets intersect to the feasible durations,
//     f(T) = Pmax(T) - D,   g(T) = D - Pmin(T),
// both -inf where no profile of duration T reaches (vf, af). Beyond Tc both
// are linear with slopes sf = vmax and sg = -vmin. f and g share one scratch
// profile, so the problem is used by one caller at a time.
struct DurationProblem {
  MaxContext hi;  // maximiser: its final position is Pmax
  MaxContext lo;  // mirrored maximiser: its final position is -Pmin
  double pf;      // target position, unit
  double Tc;      // from here on both extremal profiles cruise, s
  double ptol;    // position_tolerance(D), unit
  double tau;     // time_scale(), s
  double sf, sg;  // slopes of f and g beyond Tc, unit/s
  Profile prof;   // scratch of f and g

  DurationProblem(const AxisState& s, const AxisState& target, const AxisLimits& l)
      : hi(s, target.v, target.a, l),
        lo(MaxContext::mirrored(s, target.v, target.a, l)),
        pf(target.p),
        Tc(std::max({hi.fastest.duration, hi.up.duration + hi.down.duration,
                     lo.up.duration + lo.down.duration})),
        ptol(position_tolerance(target.p - s.p)),
        tau(time_scale(s, target, l)),
        sf(l.vmax),
        sg(-l.vmin) {}
  double f(double T) {
    if (!max_profile(hi, T, prof)) return -kInf;
    return prof.p[prof.n] - pf;
  }
  double g(double T) {
    if (!max_profile(lo, T, prof)) return -kInf;
    return pf + prof.p[prof.n];
  }
};

// Bracketed root of a continuous function with F(lo) < 0 <= F(hi) by the
// Illinois variant of regula falsi (bisection where a value is infinite).
// Stops once |F| <= ftol or the bracket is at rounding level.
template <typename F>
double bracketed_root(F&& fun, double lo, double hi, double flo, double fhi, double ftol) {
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    if (hi - lo <= 1e-14 * (1.0 + hi)) break;
    double x = 0.5 * (lo + hi);
    if (std::isfinite(flo) && std::isfinite(fhi)) {
      const double xs = hi - fhi * (hi - lo) / (fhi - flo);
      if (xs > lo && xs < hi) x = xs;
    }
    const double fx = fun(x);
    // Converged in value and, when the function is flat, in time as well: a
    // duration error would otherwise drift across re-planning cycles.
    if (fx == 0.0 || (std::abs(fx) <= ftol && hi - lo <= 1e-9 * (1.0 + hi))) return x;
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

// Sorted disjoint intervals, the last one possibly unbounded.
struct IntervalList {
  static constexpr int kMax = FeasibleDurations::kMaxIntervals;
  int count = 0;
  double lo[kMax] = {}, hi[kMax] = {};
  void open(double t) {
    if (count == kMax) return;
    lo[count] = t;
    hi[count] = kInf;
    ++count;
  }
  void close(double t) {
    if (count > 0) hi[count - 1] = t;
  }
};

// {T in [Tv, inf) : fun(T) >= 0} for a continuous fun that is linear with
// slope > 0 beyond Tc, from its values on the grid (values[k] at times[k],
// k = 0..m, times[m] = Tc): every sign change is refined by a bracketed root
// of fun itself, and the linear tail is solved exactly (unbounded) or the
// set is closed at times[m] (bounded). At the ends, where the extremal
// profiles coincide, fun >= -tol counts as non-negative.
template <typename F>
IntervalList sign_intervals(F&& fun, const double* times, const double* values, int m, double slope,
                            double tol, bool unbounded) {
  const double ftol = 1e-2 * tol;
  IntervalList out;
  bool in_prev = values[0] >= -tol;
  if (in_prev) out.open(times[0]);
  for (int k = 1; k <= m; ++k) {
    // The closed end of a bounded interval is, like Tv, a duration where the
    // extremal profiles coincide: allow the same tolerance there.
    const bool in = values[k] >= (k == m && !unbounded ? -tol : 0.0);
    if (in != in_prev) {
      const double t0 = times[k - 1], t1 = times[k];
      if (in) {
        out.open(values[k - 1] >= 0.0
                     ? t0
                     : bracketed_root(fun, t0, t1, values[k - 1], values[k], ftol));
      } else if (values[k - 1] > 0.0) {
        auto neg = [&](double T) { return -fun(T); };
        out.close(bracketed_root(neg, t0, t1, -values[k - 1], -values[k], ftol));
      } else {
        out.close(t0);
      }
    }
    in_prev = in;
  }
  if (!unbounded) {
    out.close(times[m]);
  } else if (!in_prev && std::isfinite(values[m])) {
    out.open(times[m] - values[m] / slope);
  }
  return out;
}

// Appends {T in [a, b] : f(T) >= 0 and g(T) >= 0} of problem p to `out`,
// for f, g continuous on [a, b]; b = +inf means beyond Tc, where f and g are
// linear (see the file comment). Both are sampled on a grid over [a, b] (or
// [a, Tc]) that is quadratically denser near a, each one's own sign changes
// are refined (each varies slowly even where the window between them is
// narrow), and the two sets are intersected.
void scan_intervals(DurationProblem& p, double a, double b, FeasibleDurations& out) {
  auto f = [&p](double T) { return p.f(T); };
  auto g = [&p](double T) { return p.g(T); };
  const bool unbounded = std::isinf(b);
  const double end = unbounded ? std::max(a, p.Tc) : b;
  double times[kGrid + 1], fv[kGrid + 1], gv[kGrid + 1];
  const int m = fill_grid(a, end, p.tau, times);
  for (int k = 0; k <= m; ++k) {
    fv[k] = f(times[k]);
    gv[k] = g(times[k]);
  }
  const IntervalList fs = sign_intervals(f, times, fv, m, p.sf, p.ptol, unbounded);
  const IntervalList gs = sign_intervals(g, times, gv, m, p.sg, p.ptol, unbounded);
  int i = 0, j = 0;
  while (i < fs.count && j < gs.count && out.count < FeasibleDurations::kMaxIntervals) {
    const double lo = std::max(fs.lo[i], gs.lo[j]), hi = std::min(fs.hi[i], gs.hi[j]);
    if (lo <= hi) {
      out.lo[out.count] = lo;
      out.hi[out.count] = hi;
      ++out.count;
    }
    (fs.hi[i] < gs.hi[j] ? i : j)++;
  }
}

// The earliest T in [a, b] with f(T) >= 0 and g(T) >= 0 (same conventions
// as scan_intervals, sf and sg the slopes beyond Tc), walking the grid cell
// by cell and stopping at the first cell where both sets overlap, so that
// finding a minimum duration costs only the evaluations up to it. f is
// evaluated at every grid point, g only in cells where f is non-negative
// somewhere; first_feasible() below calls it with the function that is
// negative at a in the role of f (f + g = Pmax - Pmin >= 0, so at most one
// of them is negative anywhere).
template <typename F, typename G>
bool walk_feasible(F&& f, G&& g, double f0, double g0, double a, double b, double Tc, double tau,
                   double sf, double sg, double tol, double& T) {
  const bool unbounded = std::isinf(b);
  const double end = unbounded ? std::max(a, Tc) : b;
  const double ftol = 1e-2 * tol;
  double t0 = a;
  bool fin = f0 >= -tol, gin = g0 >= -tol;
  double times[kGrid + 1];
  const int m = fill_grid(a, end, tau, times);
  auto neg_f = [&](double x) { return -f(x); };
  auto neg_g = [&](double x) { return -g(x); };
  bool g_known = true;  // g is evaluated only in cells where f is non-negative somewhere
  for (int k = 1; k <= m; ++k) {
    const double t1 = times[k];
    const double floor1 = (k == m && !unbounded) ? -tol : 0.0;
    const double f1 = f(t1);
    const bool fin1 = f1 >= floor1;
    if (fin || fin1) {
      if (!g_known) {
        g0 = g(t0);
        gin = g0 >= 0.0;
        g_known = true;
      }
      const double g1 = g(t1);
      const bool gin1 = g1 >= floor1;
      if (gin || gin1) {
        // Where f and g enter or leave their non-negative sets in the cell.
        double rf = t0, rg = t0;
        if (fin1 && !fin) rf = f0 >= 0.0 ? t0 : bracketed_root(f, t0, t1, f0, f1, ftol);
        if (!fin1 && fin) rf = f0 > 0.0 ? bracketed_root(neg_f, t0, t1, -f0, -f1, ftol) : t0;
        if (gin1 && !gin) rg = g0 >= 0.0 ? t0 : bracketed_root(g, t0, t1, g0, g1, ftol);
        if (!gin1 && gin) rg = g0 > 0.0 ? bracketed_root(neg_g, t0, t1, -g0, -g1, ftol) : t0;
        if (fin1 && gin1) {
          T = std::max(fin ? t0 : rf, gin ? t0 : rg);
          return true;
        }
        if (fin1 && !fin && gin && !gin1 && rf <= rg) {  // f enters before g leaves
          T = rf;
          return true;
        }
        if (gin1 && !gin && fin && !fin1 && rg <= rf) {  // g enters before f leaves
          T = rg;
          return true;
        }
      }
      g0 = g1;
      gin = gin1;
    } else {
      g_known = false;
    }
    t0 = t1, f0 = f1, fin = fin1;
  }
  if (!unbounded) return false;
  if (!g_known) g0 = g(end);
  T = end;
  if (f0 < 0.0) T = std::max(T, end - f0 / sf);
  if (g0 < 0.0) T = std::max(T, end - g0 / sg);
  return std::isfinite(T);
}

// The earliest feasible T in [a, b] of problem p (conventions of
// scan_intervals): a itself, or the walk with the function that is negative
// at a in the role of f.
bool first_feasible(DurationProblem& p, double a, double b, double& T) {
  auto f = [&p](double t) { return p.f(t); };
  auto g = [&p](double t) { return p.g(t); };
  const double tol = p.ptol;
  const double f0 = f(a), g0 = g(a);
  if (f0 >= -tol && g0 >= -tol) {
    T = a;
    return true;
  }
  if (f0 >= -tol) return walk_feasible(g, f, g0, f0, a, b, p.Tc, p.tau, p.sg, p.sf, tol, T);
  return walk_feasible(f, g, f0, g0, a, b, p.Tc, p.tau, p.sf, p.sg, tol, T);
}

// A lower bound on the time to cover d > 0 (unit) from velocity v0 with
// a <= A and v <= V: no motion covers more than the integral of
// min(V, v0 + A t), which first dips (v0 < 0) and then rises, so below its
// crossing of d every duration falls short. Padded by rounding margins (a
// validated state may exceed V by its tolerance).
double reach_time(double d, double v0, double V, double A) {
  V = V * (1.0 + 1e-9) + 1e-9;
  const double t1 = std::max(0.0, (V - v0) / A);
  const double d1 = t1 * (v0 + 0.5 * A * t1);
  double t;
  if (d <= d1) {
    const double r = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * A * d));
    t = v0 > 0.0 ? 2.0 * d / (v0 + r) : (r - v0) / A;
  } else {
    t = t1 + (d - d1) / V;
  }
  return t * (1.0 - 1e-9);
}

}  // namespace

bool feasible_durations(const AxisState& s, const AxisState& target, const AxisLimits& l,
                        FeasibleDurations& out) {
  DurationProblem p(s, target, l);
  // The extremal profiles exist only where (vf, af) is reachable at all:
  // scan f and g separately on each of those intervals.
  FeasibleDurations reach;
  out.count = 0;
  if (!velocity_feasible_durations(s, target.v, target.a, l, reach)) return false;
  for (int k = 0; k < reach.count; ++k) scan_intervals(p, reach.lo[k], reach.hi[k], out);
  // Beyond both Tc and the start of the last reachable interval, f and g are
  // linear and increasing: from their roots on, every duration works.
  double end = std::max(p.Tc, reach.lo[reach.count - 1]);
  double fe = p.f(end), ge = p.g(end);
  if (!std::isfinite(fe) || !std::isfinite(ge)) {  // on the reachability boundary
    end += 1e-9 * (1.0 + end);
    fe = p.f(end);
    ge = p.g(end);
  }
  out.guaranteed = end + std::max({0.0, -fe / l.vmax, ge < 0.0 ? ge / l.vmin : 0.0});
  if (!std::isfinite(out.guaranteed)) return false;
  return out.count > 0 && std::isinf(out.hi[out.count - 1]);
}

bool minimum_duration(const AxisState& s, const AxisState& target, const AxisLimits& l, double& T) {
  if (s.v == 0.0 && s.a == 0.0 && target.v == 0.0 && target.a == 0.0) {
    T = rest_to_rest_duration(target.p - s.p, l);
    return true;
  }
  return minimum_duration_search(s, target, l, T);
}

bool minimum_duration_search(const AxisState& s, const AxisState& target, const AxisLimits& l,
                             double& T) {
  DurationProblem p(s, target, l);
  FeasibleDurations reach;
  if (!velocity_feasible_durations(s, target.v, target.a, l, reach)) return false;
  // No duration below `skip` can be feasible (see reach_time), so the walk
  // starts there.
  const double D = target.p - s.p;
  double skip = 0.0;
  if (D > p.ptol) skip = reach_time(D - p.ptol, s.v, l.vmax, l.amax);
  if (D < -p.ptol) skip = reach_time(-D - p.ptol, -s.v, -l.vmin, -l.amin);
  for (int k = 0; k < reach.count; ++k) {
    if (reach.hi[k] < skip) continue;
    const double a = std::max(reach.lo[k], skip);
    if (first_feasible(p, a, reach.hi[k], T)) return true;
  }
  return false;
}

}  // namespace ganglion
