#pragma once
/// @file result.hpp
/// Result codes and options of the online jerk-limited generator. The real-
/// time path never throws: every call returns one of these.

namespace ganglion {

/// Outcome of JerkLimitedOtg::calculate() and update().
enum class Result : int {
  /// trajectory computed (or being followed), not finished yet
  kWorking = 0,
  /// the target state has been reached
  kFinished = 1,
  /// unclassified failure
  kError = -1,
  /// non-finite values, wrong sizes, limits of the wrong sign, or a state outside its limits
  kErrorInvalidInput = -100,
  /// the synchronised duration exceeds kMaxDuration
  kErrorTrajectoryDuration = -101,
  /// a start or target state from which a limit must be violated (e.g. accelerating too hard
  /// too close to vmax)
  kErrorUnreachable = -110,
  /// no common duration found (never for valid input)
  kErrorSynchronization = -112,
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
  /// all DoFs finish together at the earliest common feasible time
  kTime,
  /// as kTime, and when start and target are collinear across DoFs (and the limits allow)
  /// every DoF is a scaled copy of the slowest, so the path is a straight line in joint space
  kPhase,
  /// every DoF runs its own minimum-time profile
  kNone,
};

/// Longest trajectory the generator will plan, s.
inline constexpr double kMaxDuration = 1e4;

}  // namespace ganglion
