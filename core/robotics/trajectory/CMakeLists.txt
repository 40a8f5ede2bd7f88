# Trajectories: polynomials, via-point splines, trapezoid/LSPB, the online
# jerk-limited generator and Cartesian paths, each file after the ones it uses.
target_sources(ganglion_robotics PRIVATE
  cubic_polynomial.cpp
  quintic_polynomial.cpp
  cubic_spline.cpp
  lspb.cpp
  trapezoidal_profile.cpp
  profile.cpp
  velocity_transfer.cpp
  profile_solver.cpp
  rest_to_rest_duration.cpp
  axis_motion.cpp
  axis_planner.cpp
  cartesian_path.cpp)
