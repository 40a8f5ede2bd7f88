#pragma once
/// @file energy.hpp
/// Kinetic and potential energy of the rigid bodies (Siciliano et al. 2009, ch. 7; the RRP
/// course report, sec. 2).
///
///   T = sum_i 1/2 v_i^T I_i v_i        (spatial velocity and inertia, body i's coordinates)
///   U = - sum_i m_i g^T p_Ci           (p_Ci the centre of mass of body i in the base, m)
///
/// T equals 1/2 qdot^T M(q) qdot (crba.hpp), without the rotor terms.
/// Real-time safe: no allocation, no exceptions.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Kinetic energy of the bodies at q (nq), rad or m, and qdot (nq), rad/s or m/s; J.
/// Writes data.body_v and the joint transforms.
double kinetic_energy(const Model& model, Data& data, const JointVector& q,
                      const JointVector& qdot);

/// Potential energy in model.gravity at q (nq), zero at the base origin; J.
/// Runs forward_kinematics (writes data.body_pose and data.frame_pose).
double potential_energy(const Model& model, Data& data, const JointVector& q);

}  // namespace ganglion
