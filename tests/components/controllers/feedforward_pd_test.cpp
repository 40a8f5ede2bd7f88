// controllers.feedforward_pd: tau = M(q_d) qddot_d + h(q_d, qdot_d) (CRBA and
// RNEA separately) + Kp e + Kd edot; on the desired trajectory the feed-forward
// alone gives qddot_d through ABA.
#include <doctest/doctest.h>

#include "component_rig.hpp"
#include "controller_test_util.hpp"
#include "controllers/feedforward_pd.hpp"
#include "robotics/dynamics/aba.hpp"
#include "robotics/dynamics/crba.hpp"
#include "robotics/dynamics/rnea.hpp"

using namespace ganglion;
using ganglion::components::FeedforwardPd;

TEST_CASE("feedforward_pd: inverse dynamics at the plan plus PD on the error") {
  std::uint64_t salt = 300;
  for (const std::string& file : test::controller_model_files()) {
    CAPTURE(file);
    const Model m = test::load_model(file);
    const int n = m.nq();
    Data d(m);
    auto gen = test::rng(++salt);
    for (int trial = 0; trial < 10; ++trial) {
      JointState s(n);
      JointCommand r(n);
      r.q = test::random_q(m, gen, 0.05);
      r.qdot = test::random_vector(n, gen, 1.5);
      r.qddot = test::random_vector(n, gen, 3.0);
      const bool on_plan = trial % 2 == 0;  // every other trial: q = q_d, qdot = qdot_d
      s.q = on_plan ? r.q : test::random_q(m, gen, 0.05);
      s.qdot = on_plan ? r.qdot : test::random_vector(n, gen, 1.5);
      const JointVector kp = test::random_gains(n, gen, 50.0, 300.0);
      const JointVector kd = test::random_gains(n, gen, 5.0, 30.0);
      Params p;
      p.set("model", test::model_path(file));
      p.set("kp", test::to_param(kp));
      p.set("kd", test::to_param(kd));
      test::Rig<FeedforwardPd> rig(p);
      auto state = rig.feed<JointState>("state");
      auto ref = rig.feed<JointCommand>("reference");
      rig.start();
      rig.push(*state, s);
      rig.push(*ref, r);
      REQUIRE_FALSE(rig.tick().faulted);
      const JointVector tau = rig.component().effort.sample().value.tau;

      const JointMatrix M_d = crba(m, d, r.q);
      const JointVector h_d = nonlinear_effects(m, d, r.q, r.qdot);
      const JointVector expected =
          M_d * r.qddot + h_d + kp.cwiseProduct(r.q - s.q) + kd.cwiseProduct(r.qdot - s.qdot);
      CHECK(test::max_abs_diff(tau, expected) < 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()));
      if (on_plan) {
        const JointVector qddot = aba(m, d, s.q, s.qdot, tau);
        CHECK(test::max_abs_diff(qddot, r.qddot) < 1e-9 * (1.0 + r.qddot.cwiseAbs().maxCoeff()));
      }
    }
  }
}
