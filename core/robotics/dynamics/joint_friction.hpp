#pragma once
/// @file joint_friction.hpp
/// Joint friction efforts, from each joint's JointDrive (the RRP course report's
/// motor model, sec. 3; Siciliano et al. 2009, ch. 7; plus the Panda's
/// identified sigmoid, Gaz et al. 2019):
///
///   tau_f = F_v qdot + F_s sign(qdot)
///         + A / (1 + exp(-alpha (qdot + s))) - A / (1 + exp(-alpha s))
///
/// The effort friction takes from the drive: the joint efforts of a motion are
/// rnea(q, qdot, qddot) + tau_f. tau_f(0) = 0 (sign(0) = 0).
///
/// Real-time safe: no allocation, no exceptions.

#include "robotics/model/data.hpp"
#include "robotics/model/model.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// Friction efforts (nq), N*m or N, at qdot (nq), rad/s or m/s, into
/// data.tau_friction; returns it.
const JointVector& joint_friction(const Model& model, Data& data, const JointVector& qdot);

}  // namespace ganglion
