#pragma once
/// @file kdl_panda_dynamics.hpp
/// The Panda as an Orocos KDL chain with the link inertias of Gaz et al. 2019
/// (shared/data/panda_parameters.md), typed in here from the table rather
/// than read through our loaders, as an independent dynamics oracle.
///
/// KDL expresses a segment's inertia in its tip frame. Each joint i is one
/// segment [RotZ, tip Tz(d_i)] whose tip is the modified-DH frame i (where the
/// table gives the inertia), followed by a fixed segment Rx(alpha_i) Tx(a_i)
/// to the next joint.

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>

#include <array>
#include <cmath>
#include <string>

#include "kdl_panda.hpp"  // the DH table and dh_pre()

namespace ganglion::test {

inline KDL::Chain kdl_panda_dynamics_chain() {
  const auto rows = panda_dh_rows();
  // m, com (x, y, z), Ixx, Iyy, Izz, Ixy, Ixz, Iyz: kg, m, kg*m^2 in DH frame i, about the com.
  const std::array<std::array<double, 10>, 7> links{{
      {4.970684, 0.003875, 0.002081, -0.04762, 0.70337, 0.70661, 0.0091170, -0.00013900, 0.0067720,
       0.019169},
      {0.646926, -0.003141, -0.02872, 0.003495, 0.0079620, 0.028110, 0.025995, -0.0039250, 0.010254,
       0.00070400},
      {3.228604, 0.027518, 0.039252, -0.066502, 0.037242, 0.036155, 0.010830, -0.0047610, -0.011396,
       -0.012805},
      {3.587895, -0.05317, 0.104419, 0.027454, 0.025853, 0.019552, 0.028323, 0.0077960, -0.0013320,
       0.0086410},
      {1.225946, -0.011953, 0.041065, -0.038437, 0.035549, 0.029474, 0.0086270, -0.0021170,
       -0.0040370, 0.00022900},
      {1.666555, 0.060149, -0.014117, -0.010517, 0.0019640, 0.0043540, 0.0054330, 0.00010900,
       -0.0011580, 0.00034100},
      {0.735522, 0.010517, -0.004252, 0.061597, 0.012516, 0.010027, 0.0048150, -0.00042800,
       -0.0011960, -0.00074100},
  }};
  const auto pre = dh_pre;
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::None), pre(rows[0])));
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& l = links[i];
    const KDL::RigidBodyInertia inertia(l[0], KDL::Vector(l[1], l[2], l[3]),
                                        KDL::RotationalInertia(l[4], l[5], l[6], l[7], l[8], l[9]));
    const std::string name = "link" + std::to_string(i + 1);
    chain.addSegment(KDL::Segment(name, KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame(KDL::Vector(0, 0, rows[i].d)), inertia));
    chain.addSegment(
        KDL::Segment(name + "_to_next", KDL::Joint(KDL::Joint::None), pre(rows[i + 1])));
  }
  return chain;
}

}  // namespace ganglion::test
