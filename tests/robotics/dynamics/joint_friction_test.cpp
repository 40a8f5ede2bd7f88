// Joint friction: the viscous + Coulomb law, and the Panda's sigmoid law with
// the identified parameters of Gaz et al. 2019 (shared/data/panda_parameters.md):
// zero at rest, its limits at large speeds, its slope at rest; no allocation.
#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "dynamics_test_util.hpp"
#include "robotics/dynamics/joint_friction.hpp"
#include "support/alloc_counter.hpp"

using ganglion::JointVector;

TEST_CASE("Viscous and Coulomb friction: F_v qdot + F_s sign(qdot)") {
  ganglion::Model m = ganglion::test::load_dynamics_model("rrp/rrp.urdf");
  m.joints[0].drive.viscous_friction = 0.5;
  m.joints[0].drive.coulomb_friction = 0.2;
  m.joints[2].drive.coulomb_friction = 3.0;
  ganglion::Data d(m);
  JointVector qd(3);
  qd << -2.0, 1.0, 0.0;
  const JointVector& f = ganglion::joint_friction(m, d, qd);
  CHECK(f[0] == doctest::Approx(0.5 * -2.0 - 0.2));
  CHECK(f[1] == 0.0);
  CHECK(f[2] == 0.0);  // sign(0) = 0
  qd << 0.0, 0.0, 0.1;
  CHECK(ganglion::joint_friction(m, d, qd)[2] == doctest::Approx(3.0));
}

TEST_CASE("The Panda's sigmoid friction: zero at rest, bounded, slope at rest") {
  // A, s, alpha per joint (panda_parameters.md). The law's limits are
  // A - A / (1 + exp(-alpha s)) for qdot -> +inf and -A / (1 + exp(-alpha s))
  // for qdot -> -inf; its slope at rest is A alpha e / (1 + e)^2, e = exp(-alpha s).
  const std::array<std::array<double, 3>, 7> p{{{0.54615, 0.039533, 5.1181},
                                                {0.87224, 0.025882, 9.0657},
                                                {0.64068, -0.04607, 10.136},
                                                {1.2794, 0.036194, 5.5903},
                                                {0.83904, 0.026226, 8.3469},
                                                {0.30301, -0.021047, 17.133},
                                                {0.56489, 0.0035526, 10.336}}};
  ganglion::Model m = ganglion::test::load_dynamics_model("panda/panda.urdf");
  for (std::size_t i = 0; i < 7; ++i) {
    m.joints[i].drive.sigmoid_amplitude = p[i][0];
    m.joints[i].drive.sigmoid_offset = p[i][1];
    m.joints[i].drive.sigmoid_steepness = p[i][2];
  }
  ganglion::Data d(m);
  CHECK(ganglion::joint_friction(m, d, JointVector::Zero(7)).cwiseAbs().maxCoeff() == 0.0);
  const JointVector fast_plus = ganglion::joint_friction(m, d, JointVector::Constant(7, 100.0));
  const JointVector fast_minus = ganglion::joint_friction(m, d, JointVector::Constant(7, -100.0));
  const double h = 1e-6;
  // Copies: joint_friction returns a reference to data.tau_friction.
  const JointVector above = ganglion::joint_friction(m, d, JointVector::Constant(7, h));
  const JointVector below = ganglion::joint_friction(m, d, JointVector::Constant(7, -h));
  const JointVector slope = (above - below) / (2.0 * h);
  for (int i = 0; i < 7; ++i) {
    const double A = p[static_cast<std::size_t>(i)][0], s = p[static_cast<std::size_t>(i)][1];
    const double alpha = p[static_cast<std::size_t>(i)][2];
    const double e = std::exp(-alpha * s);
    CHECK(fast_plus[i] == doctest::Approx(A - A / (1.0 + e)).epsilon(1e-9));
    CHECK(fast_minus[i] == doctest::Approx(-A / (1.0 + e)).epsilon(1e-9));
    CHECK(slope[i] == doctest::Approx(A * alpha * e / ((1.0 + e) * (1.0 + e))).epsilon(1e-6));
  }
  if (ganglion::test::allocation_counting_available()) {
    const JointVector qd = JointVector::Constant(7, 0.3);
    ganglion::test::AllocationGuard guard;
    ganglion::joint_friction(m, d, qd);
    CHECK(guard.count() == 0);
  }
  // The shipped DH model carries the same identified parameters.
  const ganglion::Model dh = ganglion::test::load_model("panda/panda_dh.yaml");
  for (std::size_t i = 0; i < 7; ++i) {
    CAPTURE(i);
    CHECK(dh.joints[i].drive.sigmoid_amplitude == p[i][0]);
    CHECK(dh.joints[i].drive.sigmoid_offset == p[i][1]);
    CHECK(dh.joints[i].drive.sigmoid_steepness == p[i][2]);
  }
}
