# Robotics test suites: one subdirectory per area of core/robotics.
add_subdirectory(trajectory)
