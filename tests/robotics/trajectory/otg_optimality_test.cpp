// Minimum-time optimality of the jerk-limited generator for one DoF, against
// computations that share nothing with it: the textbook closed form of the
// symmetric rest-to-rest S-curve (all seven phase durations), and a brute-
// force search over the switching times of every bang-bang jerk profile
// (+J, -J, +J or -J, +J, -J; Pontryagin allows at most two switches when no
// acceleration or velocity limit is active).
#include <doctest/doctest.h>

#include <cmath>
#include <iomanip>
#include <random>
#include <vector>

#include "otg_test_support.hpp"
#include "support/test_options.hpp"

using namespace otg_test;

namespace {

double otg_duration(double p0, double v0, double a0, double pf, double vf, double af, double V,
                    double A, double J, Result& r) {
  InputParameter<1> in;
  in.current_position[0] = p0;
  in.current_velocity[0] = v0;
  in.current_acceleration[0] = a0;
  in.target_position[0] = pf;
  in.target_velocity[0] = vf;
  in.target_acceleration[0] = af;
  in.max_velocity[0] = V;
  in.max_acceleration[0] = A;
  in.max_jerk[0] = J;
  JerkLimitedOtg<1> otg;
  Trajectory<1> t;
  r = otg.calculate(in, t);
  return t.duration();
}

// Rest-to-rest S-curve. Speeding up from rest to a peak vp and back to zero
// acceleration takes t_acc(vp) = vp / A + A / J if vp >= A^2 / J (the
// acceleration reaches A), else 2 sqrt(vp / J); by symmetry it covers
// vp t_acc / 2. So a cruise at V exists iff d >= V t_acc(V); otherwise the
// peak solves d = vp t_acc(vp).
double s_curve_duration(double d, double V, double A, double J) {
  auto t_acc = [&](double vp) { return vp >= A * A / J ? vp / A + A / J : 2 * std::sqrt(vp / J); };
  if (d >= V * t_acc(V)) return 2 * t_acc(V) + (d - V * t_acc(V)) / V;
  double vp = A * (-A / J + std::sqrt(A * A / (J * J) + 4 * d / A)) / 2;  // vp^2/A + vp A/J = d
  if (vp < A * A / J) vp = std::cbrt(d * d * J / 4);                      // 2 vp^1.5 / sqrt(J) = d
  return 2 * t_acc(vp);
}

// End state after jerks s J, -s J, s J for t1, t2, t3 from (0, v0, a0).
void three_ramps(double s, double J, double v0, double a0, double t1, double t2, double t3,
                 double& p, double& v, double& a) {
  p = 0, v = v0, a = a0;
  const double t[3] = {t1, t2, t3}, j[3] = {s * J, -s * J, s * J};
  for (int k = 0; k < 3; ++k) {
    p += t[k] * (v + t[k] * (a / 2 + t[k] * j[k] / 6));
    v += t[k] * (a + t[k] * j[k] / 2);
    a += t[k] * j[k];
  }
}

// Brute force: for each shape s and each t1 on a fine grid, t3 follows from
// the final acceleration and t2 from the final velocity (a quadratic in t2,
// fitted exactly from three evaluations); sign changes of the position
// residual along each root branch are refined by bisection in t1. Returns
// the shortest total time of all valid profiles found (inf if none).
double brute_force_min_time(double D, double v0, double a0, double vf, double af, double J,
                            double t1_max) {
  double best = INFINITY;
  for (double s : {1.0, -1.0}) {
    const double c = s * (af - a0) / J;  // t3 = t2 - t1 + c
    // Root k (0: smaller, 1: larger) of the velocity equation for this t1,
    // with the position residual and total time; false if invalid.
    auto branch = [&](double t1, int k, double& resid, double& total) {
      auto vres = [&](double t2) {
        double p, v, a;
        three_ramps(s, J, v0, a0, t1, t2, t2 - t1 + c, p, v, a);
        return v - vf;
      };
      const double y0 = vres(0), y1 = vres(1), y2 = vres(2);
      const double qa = (y2 - 2 * y1 + y0) / 2, qb = y1 - y0 - qa, qc = y0;
      double roots[2];
      int n = 0;
      if (std::abs(qa) < 1e-14) {
        if (std::abs(qb) > 1e-14) roots[n++] = -qc / qb;
      } else {
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0) return false;
        const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
        roots[n++] = q / qa;
        if (q != 0) roots[n++] = qc / q;
        if (n == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
      }
      if (k >= n) return false;
      const double t2 = roots[k], t3 = t2 - t1 + c;
      if (t2 < -1e-12 || t3 < -1e-12) return false;
      double p, v, a;
      three_ramps(s, J, v0, a0, t1, t2, t3, p, v, a);
      resid = p - D;
      total = t1 + t2 + t3;
      return true;
    };
    const int grid = 4000;
    for (int k = 0; k < 2; ++k) {
      double prev_t1 = 0, prev_r = 0;
      bool prev_ok = false;
      for (int g = 0; g <= grid; ++g) {
        const double t1 = t1_max * g / grid;
        double r, total;
        const bool ok = branch(t1, k, r, total);
        if (ok && std::abs(r) < 1e-12) best = std::min(best, total);
        // Where the branch ends inside this cell (the two roots of the
        // velocity quadratic meet: time-optimal solutions often sit right
        // next to that fold), move the cell's invalid end onto the fold.
        double end_t1 = t1, end_r = r;
        bool end_ok = ok;
        if (ok != prev_ok && g > 0) {
          double good = ok ? t1 : prev_t1, bad = ok ? prev_t1 : t1;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (good + bad);
            double rm, tm;
            (branch(mid, k, rm, tm) ? good : bad) = mid;
          }
          double rg, tg;
          if (branch(good, k, rg, tg)) {
            if (std::abs(rg) < 1e-9) best = std::min(best, tg);
            if (ok) {
              prev_t1 = good, prev_r = rg, prev_ok = true;
            } else {
              end_t1 = good, end_r = rg, end_ok = true;
            }
          }
        }
        if (end_ok && prev_ok && (end_r > 0) != (prev_r > 0)) {
          double lo = prev_t1, hi = end_t1, rlo = prev_r;
          for (int it = 0; it < 100; ++it) {
            const double mid = 0.5 * (lo + hi);
            double rm, tm;
            if (!branch(mid, k, rm, tm)) break;
            if ((rm > 0) == (rlo > 0)) {
              lo = mid, rlo = rm;
            } else {
              hi = mid;
            }
          }
          double rr, tt;
          if (branch(0.5 * (lo + hi), k, rr, tt) && std::abs(rr) < 1e-7) best = std::min(best, tt);
        }
        prev_ok = ok, prev_r = r, prev_t1 = t1;
      }
    }
  }
  return best;
}

}  // namespace

TEST_CASE("rest-to-rest minimum time equals the closed-form S-curve") {
  Rng rng(ganglion::test::options().seed + 20);
  const auto n = ganglion::test::count_or(20000);
  double worst = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const double V = rng.U(0.1, 12), A = rng.U(0.1, 12), J = rng.U(0.1, 12);
    const double p0 = rng.U(-8, 8), pf = rng.U(-8, 8);
    Result r;
    const double T = otg_duration(p0, 0, 0, pf, 0, 0, V, A, J, r);
    REQUIRE(r == Result::kWorking);
    const double expect = s_curve_duration(std::abs(pf - p0), V, A, J);
    worst = std::max(worst, std::abs(T - expect) / (1 + expect));
  }
  MESSAGE("worst relative difference to the closed form: " << worst);
  CHECK(worst < 1e-9);
}

TEST_CASE("full-state minimum time equals a brute-force search over switching times") {
  // Velocity and acceleration limits far away: only the jerk limit binds, so
  // the optimum is one of the two three-ramp shapes the search covers.
  Rng rng(ganglion::test::options().seed + 21);
  const int n = static_cast<int>(ganglion::test::count_or(2000) / 20 + 40);
  int compared = 0;
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const double J = rng.U(0.5, 5);
    const double D = rng.U(-3, 3), v0 = rng.U(-2, 2), a0 = rng.U(-2, 2);
    const double vf = rng.U(-2, 2), af = rng.U(-2, 2);
    Result r;
    const double T = otg_duration(0, v0, a0, D, vf, af, 1e4, 1e4, J, r);
    REQUIRE(r == Result::kWorking);
    const double brute = brute_force_min_time(D, v0, a0, vf, af, J, 1.5 * T + 1e-3);
    // The search must find the generator's optimum, and nothing faster.
    CHECK(brute >= T * (1 - 1e-7));
    if (brute < T * (1 - 1e-7)) {
      MESSAGE(std::setprecision(17) << "AxisState s{0, " << v0 << ", " << a0 << "}, t{" << D << ", "
                                    << vf << ", " << af << "}; J=" << J);
    }
    if (std::isfinite(brute)) {
      ++compared;
      worst = std::max(worst, std::abs(brute - T) / (1 + T));
    }
  }
  MESSAGE("compared " << compared << " of " << n << ", worst relative difference " << worst);
  // The grid search itself can miss an optimum that sits exactly on a fold
  // of its root branches (about 1 in 5000 problems); it never finds a
  // faster profile than the generator's.
  CHECK(compared >= n - n / 100 - 1);
  CHECK(worst < 1e-6);
}

TEST_CASE("closed-form rest-to-rest duration equals the general duration search") {
  // Asymmetric limits reach every branch of the closed form (cruise, two
  // triangles, two trapezoids, one of each); the general search walks the
  // extremal-profile grid and knows nothing of the closed form.
  Rng rng(ganglion::test::options().seed + 22);
  const auto n = ganglion::test::count_or(20000);
  double worst = 0;
  int mixed = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    AxisLimits l;
    l.vmax = rng.U(0.1, 12);
    l.vmin = k % 2 == 0 ? -l.vmax : -rng.U(0.1, 12);
    l.amax = rng.U(0.1, 12);
    l.amin = k % 2 == 0 ? -l.amax : -rng.U(0.1, 12);
    l.jmax = rng.U(0.1, 12);
    const AxisState s{rng.U(-8, 8), 0, 0}, t{rng.U(-8, 8), 0, 0};
    double searched = 0;
    REQUIRE(minimum_duration_search(s, t, l, searched));
    const double closed = rest_to_rest_duration(t.p - s.p, l);
    worst = std::max(worst, std::abs(closed - searched) / (1 + searched));
    // One trapezoid and one triangle (the Newton branch): the distance
    // covered at peak velocity vp (either half: vp times half its duration)
    // passes d between the two acceleration limits' vp = c^2 / J, below the
    // velocity limit.
    const double A = t.p > s.p ? l.amax : -l.amin, B = t.p > s.p ? -l.amin : l.amax;
    const double V = t.p > s.p ? l.vmax : -l.vmin, J = l.jmax, d = std::abs(t.p - s.p);
    auto half = [&](double vp, double c) {
      return vp >= c * c / J ? vp / c + c / J : 2 * std::sqrt(vp / J);
    };
    auto dist = [&](double vp) { return vp * (half(vp, A) + half(vp, B)) / 2; };
    const double v1 = std::min(A, B) * std::min(A, B) / J, v2 = std::max(A, B) * std::max(A, B) / J;
    if (v1 < V && dist(v1) < d && dist(std::min(v2, V)) > d) ++mixed;
  }
  MESSAGE("worst relative difference: " << worst << "; one trapezoid, one triangle: " << mixed);
  CHECK(worst < 1e-9);
  CHECK(mixed > static_cast<int>(n / 100));
}
