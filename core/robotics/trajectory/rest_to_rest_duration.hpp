#pragma once
/// @file rest_to_rest_duration.hpp
/// The minimum duration of a rest-to-rest move of one DoF in closed form: the
/// shortcut minimum_duration() (profile_solver.hpp) takes when the start and
/// the target are at rest, instead of its grid walk.

#include "robotics/trajectory/velocity_transfer.hpp"

namespace ganglion {

/// Closed-form minimum duration (s) of a rest-to-rest move by D (unit),
/// asymmetric limits allowed. The time-optimal profile speeds up to a peak
/// velocity vp under the acceleration limit of the direction of motion,
/// possibly cruises at the velocity limit, and slows down under the
/// opposite limit; each half is a trapezoid in acceleration (vp >= c^2 / J,
/// lasting vp / c + c / J) or a triangle (2 sqrt(vp / J)) and covers vp
/// times half its duration. With a cruise the duration is explicit;
/// otherwise vp solves a cubic-root, quadratic or (one trapezoid, one
/// triangle: only with asymmetric limits) a quartic equation in sqrt(vp),
/// the last by a monotone Newton iteration. For a rest-to-rest DoF every
/// duration from this one on is feasible (waiting at the start is allowed),
/// so there are no blocked intervals.
double rest_to_rest_duration(double D, const AxisLimits& lim);

}  // namespace ganglion
