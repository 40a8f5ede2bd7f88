// Forward dynamics: ABA inverts RNEA (1e-10) on every model, ABA and the
// Cholesky solve agree, M^-1 is the inverse of M, a free swing conserves
// energy up to the integrator's (RK4) error, and zero allocation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "dynamics_test_util.hpp"
#include "robotics/dynamics/aba.hpp"
#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/energy.hpp"
#include "robotics/dynamics/forward_dynamics.hpp"
#include "robotics/dynamics/rnea.hpp"
#include "support/alloc_counter.hpp"

using ganglion::JointVector;
using ganglion::test::max_abs_diff;

TEST_CASE("ABA(RNEA(qddot)) recovers qddot to 1e-10; ABA and Cholesky agree") {
  std::uint64_t salt = 800;
  for (const std::string& file : ganglion::test::dynamics_model_files()) {
    CAPTURE(file);
    ganglion::Model m = ganglion::test::load_dynamics_model(file);
    for (std::size_t i = 0; i < m.joints.size(); i += 2) {  // rotors on every other joint
      m.joints[i].drive.rotor_inertia = 2e-4;
      m.joints[i].drive.gear_ratio = 5.0;
    }
    ganglion::Data d(m);
    auto gen = ganglion::test::rng(++salt);
    const auto n = ganglion::test::count_or(200);
    for (std::uint64_t k = 0; k < n; ++k) {
      const JointVector q = ganglion::test::random_q(m, gen);
      const JointVector qd = ganglion::test::random_vector(m.nq(), gen, 2.0);
      const JointVector qdd = ganglion::test::random_vector(m.nq(), gen, 10.0);
      const JointVector tau = ganglion::rnea(m, d, q, qd, qdd);
      CHECK(max_abs_diff(ganglion::aba(m, d, q, qd, tau), qdd) < 1e-10);
      CHECK(max_abs_diff(ganglion::forward_dynamics_cholesky(m, d, q, qd, tau), qdd) < 1e-10);
      // tau passed as data.tau itself (aliasing is allowed).
      ganglion::rnea(m, d, q, qd, qdd);
      CHECK(max_abs_diff(ganglion::forward_dynamics_cholesky(m, d, q, qd, d.tau), qdd) < 1e-10);
      ganglion::rnea(m, d, q, qd, qdd);
      CHECK(max_abs_diff(ganglion::aba(m, d, q, qd, d.tau), qdd) < 1e-10);
      const ganglion::JointMatrix Minv = ganglion::mass_matrix_inverse(m, d, q);
      const ganglion::JointMatrix M = ganglion::crba(m, d, q);
      CHECK(max_abs_diff(Minv * M, ganglion::JointMatrix::Identity(m.nq(), m.nq())) < 1e-9);
    }
  }
}

namespace {

// Largest |E(t) - E(0)| of a free swing of the Panda from rest, 2 s, classical
// Runge-Kutta 4 on (q, qdot) with qddot from ABA; J.
double free_swing_energy_error(const ganglion::Model& m, JointVector q, double dt) {
  ganglion::Data d(m);
  JointVector qd = JointVector::Zero(m.nq());
  const JointVector tau = JointVector::Zero(m.nq());
  auto energy = [&](const JointVector& qq, const JointVector& vv) {
    return ganglion::kinetic_energy(m, d, qq, vv) + ganglion::potential_energy(m, d, qq);
  };
  auto acc = [&](const JointVector& qq, const JointVector& vv) {
    return JointVector(ganglion::aba(m, d, qq, vv, tau));
  };
  const double E0 = energy(q, qd);
  double worst = 0.0;
  const int steps = static_cast<int>(2.0 / dt + 0.5);
  for (int k = 0; k < steps; ++k) {
    const JointVector a1 = acc(q, qd);
    const JointVector v2 = qd + 0.5 * dt * a1;
    const JointVector a2 = acc(q + 0.5 * dt * qd, v2);
    const JointVector v3 = qd + 0.5 * dt * a2;
    const JointVector a3 = acc(q + 0.5 * dt * v2, v3);
    const JointVector v4 = qd + dt * a3;
    const JointVector a4 = acc(q + dt * v3, v4);
    q += dt / 6.0 * (qd + 2.0 * v2 + 2.0 * v3 + v4);
    qd += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    worst = std::max(worst, std::abs(energy(q, qd) - E0));
  }
  return worst;
}

}  // namespace

TEST_CASE("A free swing conserves energy, with the error of a 4th-order integrator") {
  // Total energy of an unactuated swing is constant; with ABA as the model
  // the error must be the integrator's alone: small and shrinking as dt^4.
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  auto gen = ganglion::test::rng(810);
  const JointVector q0 = ganglion::test::random_q(m, gen, 0.3);
  const double coarse = free_swing_energy_error(m, q0, 2e-3);
  const double fine = free_swing_energy_error(m, q0, 1e-3);
  MESSAGE("free swing, 2 s: max |E - E0| = " << coarse << " J at dt = 2 ms, " << fine
                                             << " J at dt = 1 ms");
  CHECK(fine < 1e-4);
  CHECK(coarse / fine > 8.0);  // ~16 for a 4th-order method
}

TEST_CASE("ABA, Cholesky forward dynamics and M^-1 do not allocate") {
  if (!ganglion::test::allocation_counting_available()) {
    MESSAGE("allocation counting unavailable in this build");
    return;
  }
  const ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(820);
  const JointVector q = ganglion::test::random_q(m, gen);
  const JointVector qd = ganglion::test::random_vector(7, gen);
  const JointVector tau = ganglion::test::random_vector(7, gen);
  ganglion::test::AllocationGuard guard;
  ganglion::aba(m, d, q, qd, tau);
  ganglion::forward_dynamics_cholesky(m, d, q, qd, tau);
  ganglion::mass_matrix_inverse(m, d, q);
  CHECK(guard.count() == 0);
}
