#pragma once
/// @file joint_vector.hpp
/// Fixed-capacity joint-space vectors: the storage every port value and every
/// robotics algorithm uses for per-joint quantities.

#include <Eigen/Core>

namespace ganglion {

/// Largest number of joints (degrees of freedom) a JointVector can hold.
/// A 7-DoF arm with a 16-DoF hand and a few spare fits; raise it here if a
/// robot needs more. Storage is inline, so copying never allocates.
inline constexpr int kMaxJoints = 32;

/// A vector of per-joint values with run-time size n <= kMaxJoints and inline
/// storage. resize(n) within the capacity never allocates.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

/// A joint-space square matrix (n x n, n <= kMaxJoints), inline storage.
using JointMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;

}  // namespace ganglion
