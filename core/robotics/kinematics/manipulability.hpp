#pragma once
/// @file manipulability.hpp
/// Distance-to-singularity measures of a Jacobian (singularities, Siciliano et al. 2009, ch. 3).

#include "robotics/model/data.hpp"

namespace ganglion {

/// Yoshikawa's manipulability w = sqrt(det(J J^T)) of the rows `rows` of J
/// (6 for the full Jacobian, 3 for position only: the top rows); 0 at a
/// singularity. Mixed units (m and rad) when rows = 6. No allocation.
double manipulability(const Jacobian& J, int rows = 6);

/// Smallest singular value of the top `rows` rows of J (the square root of
/// the smallest eigenvalue of J J^T); 0 at a singularity. No allocation.
double smallest_singular_value(const Jacobian& J, int rows = 6);

}  // namespace ganglion
