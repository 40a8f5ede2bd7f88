// Manipulability against the planar 2R closed form a1 a2 |sin q2| and the
// singular values of an SVD of the Panda Jacobian.
#include <doctest/doctest.h>

#include <Eigen/SVD>
#include <cmath>

#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/kinematics/manipulability.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"

using ganglion::test::model_path;

namespace {


}  // namespace

TEST_CASE("manipulability: planar 2R a1 a2 |sin q2|; smallest singular value = SVD") {
  const ganglion::Model m = ganglion::test::load_model("planar_2r/planar_2r_dh.yaml");
  ganglion::Data d(m);
  auto gen = ganglion::test::rng(100);
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(m, gen);
    const ganglion::Jacobian& J = ganglion::compute_frame_jacobian(m, d, q, m.frame_id("tip"));
    CHECK(ganglion::manipulability(J, 2) ==
          doctest::Approx(0.5 * 0.4 * std::abs(std::sin(q[1]))).epsilon(1e-12));
  }
  const ganglion::Model p = ganglion::test::load_model("panda/panda.urdf");
  ganglion::Data dp(p);
  for (int k = 0; k < 50; ++k) {
    const ganglion::JointVector q = ganglion::test::random_q(p, gen);
    const ganglion::Jacobian& J = ganglion::compute_frame_jacobian(p, dp, q, p.frame_id("flange"));
    const Eigen::MatrixXd Jd = J;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd);
    CHECK(ganglion::smallest_singular_value(J) ==
          doctest::Approx(svd.singularValues().minCoeff()).epsilon(1e-9));
    CHECK(ganglion::manipulability(J) ==
          doctest::Approx(svd.singularValues().prod()).epsilon(1e-9));
  }
}
