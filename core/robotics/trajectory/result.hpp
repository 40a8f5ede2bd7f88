#pragma once
/// @file result.hpp
/// Result codes and options of the online jerk-limited generator. The real-
/// time path never throws: every call returns one of these.

namespace ganglion {

/// Outcome of JerkLimitedOtg::calculate() and update().
enum class Result : int {
  kWorking = 0,                     ///< trajectory computed (or being followed), not finished yet
  kFinished = 1,                    ///< the target state has been reached
  kError = -1,                      ///< unclassified failure
  kErrorInvalidInput = -100,        ///< non-finite values, wrong sizes, limits of the wrong sign,
                                    ///< or a state outside its limits
  kErrorTrajectoryDuration = -101,  ///< the synchronised duration exceeds kMaxDuration
  kErrorUnreachable = -110,         ///< a start or target state from which a limit must be violated
                                    ///< (e.g. accelerating too hard too close to vmax)
  kErrorSynchronization = -112,     ///< no common duration found (never for valid input)
};

/// True for the error codes.
constexpr bool is_error(Result r) {
  return static_cast<int>(r) < 0;
}

/// What the target constrains.
enum class ControlInterface {
  kPosition,  ///< reach target position, velocity and acceleration
  kVelocity,  ///< reach target velocity and acceleration; position is free
};

/// How the DoFs' durations relate.
enum class Synchronization {
  kTime,   ///< all DoFs finish together at the earliest common feasible time
  kPhase,  ///< as kTime, and when start and target are collinear across DoFs
           ///< (and the limits allow) every DoF is a scaled copy of the slowest,
           ///< so the path is a straight line in joint space
  kNone,   ///< every DoF runs its own minimum-time profile
};

/// Longest trajectory the generator will plan, s.
inline constexpr double kMaxDuration = 1e4;

}  // namespace ganglion
