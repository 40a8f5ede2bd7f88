# Trajectories: polynomials, via-point splines, trapezoid/LSPB, the online
# jerk-limited generator and Cartesian paths.
target_sources(ganglion_robotics PRIVATE
  cubic_polynomial.cpp
  quintic_polynomial.cpp
  cubic_spline.cpp
  lspb.cpp
  trapezoidal_profile.cpp
  profile.cpp
  profile_solver.cpp
  velocity_transfer.cpp
  axis_planner.cpp
  cartesian_path.cpp)
