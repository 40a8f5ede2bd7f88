// Analytical Jacobians (RPY, ZYZ) against central differences of the Euler
// angles of forward kinematics.
#include <doctest/doctest.h>

#include <cmath>

#include "robotics/kinematics/analytical_jacobian.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/math/orientation.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"

using ganglion::test::model_path;

namespace {


}  // namespace

TEST_CASE("analytical Jacobians equal finite differences of RPY and ZYZ angles") {
  const ganglion::Model m = ganglion::test::load_model("panda/panda.urdf");
  ganglion::Data d(m), fd(m);
  const int flange = m.frame_id("flange");
  auto gen = ganglion::test::rng(90);
  int checked = 0;
  for (int k = 0; k < 200 && checked < 100; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen, 0.01);
    for (auto conv : {ganglion::EulerConvention::kRpy, ganglion::EulerConvention::kZyz}) {
      auto angles = [&](const ganglion::JointVector& x) {
        const Eigen::Matrix3d R = ganglion::frame_forward_kinematics(m, fd, x, flange).linear();
        return conv == ganglion::EulerConvention::kRpy ? ganglion::rpy_from_rotation(R)
                                                       : ganglion::zyz_from_rotation(R);
      };
      const Eigen::Vector3d phi = angles(q);
      // Stay clear of the representation singularity and the +-pi wrap of the angles.
      const bool singular = conv == ganglion::EulerConvention::kRpy
                                ? std::abs(std::cos(phi[1])) < 0.1
                                : std::abs(std::sin(phi[1])) < 0.1;
      if (singular || (phi.cwiseAbs().array() > 3.0).any()) continue;
      ganglion::forward_kinematics(m, d, q);
      const ganglion::Jacobian& JA = ganglion::analytical_jacobian(m, d, flange, conv);
      const double h = 1e-6;
      for (int i = 0; i < 7; ++i) {
        ganglion::JointVector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Vector3d dphi = (angles(qp) - angles(qm)) / (2.0 * h);
        CHECK((JA.col(i).tail<3>() - dphi).norm() < 1e-7);
        CHECK((JA.col(i).head<3>() - d.J.col(i).head<3>()).norm() == 0.0);
      }
      ++checked;
    }
  }
  CHECK(checked >= 50);
}
