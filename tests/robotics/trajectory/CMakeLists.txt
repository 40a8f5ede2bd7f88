# Trajectory suites.
ganglion_add_test(NAME robotics_trajectory_polynomial_test
  SOURCES polynomial_test.cpp LIBS ganglion::robotics LABELS robotics)
ganglion_add_test(NAME robotics_trajectory_cubic_spline_test
  SOURCES cubic_spline_test.cpp LIBS ganglion::robotics LABELS robotics)
ganglion_add_test(NAME robotics_trajectory_trapezoidal_profile_test
  SOURCES trapezoidal_profile_test.cpp LIBS ganglion::robotics LABELS robotics)
ganglion_add_test(NAME robotics_trajectory_jerk_limited_otg_test
  SOURCES jerk_limited_otg_test.cpp LIBS ganglion::robotics LABELS robotics)
ganglion_add_test(NAME robotics_trajectory_otg_optimality_test
  SOURCES otg_optimality_test.cpp LIBS ganglion::robotics LABELS robotics)
ganglion_add_test(NAME robotics_trajectory_cartesian_path_test
  SOURCES cartesian_path_test.cpp LIBS ganglion::robotics LABELS robotics)
