// Constrained dynamics with Lagrange multipliers against the examples of
// Murray, Li, Sastry 1994, sec. 6.1:
// the pendulum as a particle constrained to a circle (rod tension
// m v^2 / l + m g cos(theta), and the pendulum's own equation), and the
// vertical rolling disk (nonholonomic: thetaddot = tau_theta / I_h,
// phiddot = tau_phi / (I_s + m r^2)); the constraints hold at acceleration level.
#include <doctest/doctest.h>

#include <cmath>

#include "dynamics_test_util.hpp"
#include "robotics/dynamics/constrained_dynamics.hpp"
#include "support/alloc_counter.hpp"

using ganglion::JointVector;

namespace {

ganglion::Joint joint(const char* name, ganglion::JointType type, int parent,
                      const Eigen::Vector3d& axis, const Eigen::Vector3d& offset) {
  ganglion::Joint j;
  j.name = name;
  j.type = type;
  j.parent = parent;
  j.axis = axis;
  j.placement = Eigen::Translation3d(offset);
  return j;
}

ganglion::Inertia point_mass(double m) {
  ganglion::Inertia in;
  in.mass = m;
  return in;
}

}  // namespace

TEST_CASE("Pendulum as a particle on a circle (Murray, Li, Sastry 1994): rod tension, equation") {
  // The particle moves in the vertical x-z plane on two prismatic joints; the
  // rod is the holonomic constraint x^2 + z^2 = l^2, in Pfaffian form
  // A = [x z], Adot qdot = xdot^2 + zdot^2. The constraint force -A^T lambda
  // = -lambda l r_hat pulls along the rod, so the tension is lambda l.
  const double m = 1.3, l = 0.7, g0 = 9.81;
  ganglion::Model model;
  model.name = "particle";
  using ganglion::JointType;
  model.add_joint(joint("x", JointType::kPrismatic, -1, {1, 0, 0}, {0, 0, 0}), point_mass(0.0),
                  "slider");
  model.add_joint(joint("z", JointType::kPrismatic, 0, {0, 0, 1}, {0, 0, 0}), point_mass(m),
                  "particle");
  model.gravity = Eigen::Vector3d(0, 0, -g0);
  ganglion::Data d(model);
  ganglion::ConstrainedDynamics out;
  auto gen = ganglion::test::rng(1200);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double theta = 3.0 * u(gen), thetad = 4.0 * u(gen);
    JointVector q(2), qd(2), tau = JointVector::Zero(2);
    q << l * std::sin(theta), -l * std::cos(theta);
    qd << l * std::cos(theta) * thetad, l * std::sin(theta) * thetad;
    ganglion::ConstraintMatrix A(1, 2);
    A << q[0], q[1];
    JointVector Adot_qdot(1);
    Adot_qdot << qd.squaredNorm();
    const JointVector& qdd =
        ganglion::constrained_forward_dynamics(model, d, q, qd, tau, A, Adot_qdot, out);
    const double v2 = qd.squaredNorm();
    CHECK(out.lambda[0] * l ==
          doctest::Approx(m * v2 / l + m * g0 * std::cos(theta)).epsilon(1e-12));
    const double thetadd = -(g0 / l) * std::sin(theta);
    CHECK(qdd[0] ==
          doctest::Approx(l * (std::cos(theta) * thetadd - std::sin(theta) * thetad * thetad))
              .epsilon(1e-10));
    CHECK(qdd[1] ==
          doctest::Approx(l * (std::sin(theta) * thetadd + std::cos(theta) * thetad * thetad))
              .epsilon(1e-10));
    CHECK(std::abs((A * qdd)[0] + Adot_qdot[0]) < 1e-12);
  }
}

TEST_CASE("Rolling disk (Murray, Li, Sastry 1994): nonholonomic, closed-form accelerations") {
  // q = (x, y, theta heading, phi spin); rolling without slipping:
  //   xdot = r cos(theta) phidot,  ydot = r sin(theta) phidot
  //   A = [1 0 0 -r cos(theta); 0 1 0 -r sin(theta)],
  //   Adot qdot = (r sin(theta) thetadot phidot, -r cos(theta) thetadot phidot).
  // Lagrange-d'Alembert gives I_h thetaddot = tau_theta and
  // (I_s + m r^2) phiddot = tau_phi, whatever the velocities.
  const double m = 2.0, r = 0.3;
  const double I_s = m * r * r / 2.0, I_h = m * r * r / 4.0;
  ganglion::Model model;
  model.name = "rolling_disk";
  using ganglion::JointType;
  model.add_joint(joint("x", JointType::kPrismatic, -1, {1, 0, 0}, {0, 0, 0}), point_mass(0.0),
                  "carriage_x");
  model.add_joint(joint("y", JointType::kPrismatic, 0, {0, 1, 0}, {0, 0, 0}), point_mass(0.0),
                  "carriage_y");
  model.add_joint(joint("theta", JointType::kRevolute, 1, {0, 0, 1}, {0, 0, 0}), point_mass(0.0),
                  "fork");
  ganglion::Inertia disk = point_mass(m);
  disk.inertia = Eigen::Vector3d(I_h, I_s, I_h).asDiagonal();
  model.add_joint(joint("phi", JointType::kRevolute, 2, {0, 1, 0}, {0, 0, r}), disk, "disk");
  ganglion::Data d(model);
  ganglion::ConstrainedDynamics out;
  auto gen = ganglion::test::rng(1210);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double theta = 3.0 * u(gen), thetad = 3.0 * u(gen), phid = 5.0 * u(gen);
    JointVector q(4), qd(4), tau(4);
    q << u(gen), u(gen), theta, 3.0 * u(gen);
    qd << r * std::cos(theta) * phid, r * std::sin(theta) * phid, thetad, phid;
    tau << 0.0, 0.0, u(gen), u(gen);
    ganglion::ConstraintMatrix A(2, 4);
    A << 1, 0, 0, -r * std::cos(theta), 0, 1, 0, -r * std::sin(theta);
    JointVector Adot_qdot(2);
    Adot_qdot << r * std::sin(theta) * thetad * phid, -r * std::cos(theta) * thetad * phid;
    const JointVector& qdd =
        ganglion::constrained_forward_dynamics(model, d, q, qd, tau, A, Adot_qdot, out);
    CHECK(qdd[2] == doctest::Approx(tau[2] / I_h).epsilon(1e-10));
    CHECK(qdd[3] == doctest::Approx(tau[3] / (I_s + m * r * r)).epsilon(1e-10));
    CHECK((A * qdd + Adot_qdot).cwiseAbs().maxCoeff() < 1e-12);
    // The ground's force moves the disk: m xddot = constraint force on x (no other effort).
    CHECK(out.constraint_force[0] == doctest::Approx(m * qdd[0]).epsilon(1e-10));
    CHECK(out.constraint_force[1] == doctest::Approx(m * qdd[1]).epsilon(1e-10));
  }
  if (ganglion::test::allocation_counting_available()) {
    JointVector q = JointVector::Zero(4), qd = JointVector::Zero(4), tau = JointVector::Ones(4);
    ganglion::ConstraintMatrix A(2, 4);
    A << 1, 0, 0, -r, 0, 1, 0, 0;
    const JointVector Adot_qdot = JointVector::Zero(2);
    ganglion::test::AllocationGuard guard;
    ganglion::constrained_forward_dynamics(model, d, q, qd, tau, A, Adot_qdot, out);
    CHECK(guard.count() == 0);
  }
}
