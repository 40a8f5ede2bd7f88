#pragma once
/// @file axis_motion.hpp
/// The motion of one position-controlled DoF over a fixed duration, as time
/// synchronisation builds it: the blend of the two extremal profiles of that
/// duration (fact (1) of profile_solver.hpp).

#include "robotics/trajectory/profile.hpp"
#include "robotics/trajectory/velocity_transfer.hpp"

namespace ganglion {

/// A position-controlled DoF over a fixed duration: the blend of the two
/// extremal profiles (profile_solver.hpp). weight 1 uses `upper` alone.
struct AxisMotion {
  Profile upper;        ///< maximal-displacement profile of the duration
  Profile lower;        ///< minimal-displacement profile of the duration
  double weight = 1.0;  ///< w in [0, 1]
  /// State at time t (s) since the start.
  ScalarSample at(double t) const;
  double duration() const { return upper.duration; }  ///< s
};

/// Builds the motion of duration T reaching `target`. Returns the final
/// position error (unit) that remains, 0 when T is feasible; +inf if T is
/// below the minimum transfer time.
double fixed_duration_motion(double T, const AxisState& start, const AxisState& target,
                             const AxisLimits& lim, AxisMotion& out);

}  // namespace ganglion
