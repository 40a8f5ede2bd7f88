#pragma once
/// @file kdl_panda.hpp
/// The Panda as an Orocos KDL chain, built directly from the published
/// modified-DH table (not from our loaders), to serve as an independent oracle.
///
/// Modified DH: T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i). A KDL
/// segment applies its joint first, then its tip frame, so the chain is
///   [fixed: Rx(alpha_0) Tx(a_0)] [RotZ, Tz(d_1) Rx(alpha_1) Tx(a_1)] ... [RotZ, Tz(d_7)
///   Tz(0.107)].

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <array>
#include <cmath>

#include "robotics/types/joint_vector.hpp"

namespace ganglion::test {

/// One row of the Panda's modified-DH table: (a_{i-1}, alpha_{i-1}, d_i), m and rad.
struct PandaDhRow {
  double a, alpha, d;
};

/// The published table, joints 1..7 then the flange (shared/data/panda_parameters.md).
inline std::array<PandaDhRow, 8> panda_dh_rows() {
  const double h = M_PI / 2;
  return {{{0, 0, 0.333},
           {0, -h, 0},
           {0, h, 0.316},
           {0.0825, h, 0},
           {-0.0825, -h, 0.384},
           {0, h, 0},
           {0.088, h, 0},
           {0, 0, 0.107}}};
}

/// The fixed part of a modified-DH step: Rx(alpha) Tx(a).
inline KDL::Frame dh_pre(const PandaDhRow& r) {
  return KDL::Frame(KDL::Rotation::RotX(r.alpha)) * KDL::Frame(KDL::Vector(r.a, 0, 0));
}

inline KDL::Chain kdl_panda_chain() {
  const auto rows = panda_dh_rows();
  const auto pre = dh_pre;
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::None), pre(rows[0])));
  for (std::size_t i = 0; i < 7; ++i) {
    const KDL::Frame tip = KDL::Frame(KDL::Vector(0, 0, rows[i].d)) * pre(rows[i + 1]);
    const KDL::Frame last =
        KDL::Frame(KDL::Vector(0, 0, rows[i].d)) * KDL::Frame(KDL::Vector(0, 0, rows[7].d));
    std::string name = "link";
    name += std::to_string(i + 1);
    chain.addSegment(KDL::Segment(name, KDL::Joint(KDL::Joint::RotZ), i == 6 ? last : tip));
  }
  return chain;
}

inline KDL::JntArray to_kdl(const JointVector& q) {
  KDL::JntArray out(static_cast<unsigned>(q.size()));
  for (int i = 0; i < q.size(); ++i) out(static_cast<unsigned>(i)) = q[i];
  return out;
}

inline Eigen::Matrix4d to_eigen(const KDL::Frame& f) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T(r, c) = f.M(r, c);
    T(r, 3) = f.p(r);
  }
  return T;
}

}  // namespace ganglion::test
