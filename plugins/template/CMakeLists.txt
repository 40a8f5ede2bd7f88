# An out-of-tree ganglion plugin: copy this folder, rename, and build it
# against an installed ganglion:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/ganglion/prefix
#   cmake --build build
cmake_minimum_required(VERSION 3.25)
project(my_controllers VERSION 0.1.0 LANGUAGES CXX)

find_package(ganglion REQUIRED)

# Builds libmy_controllers.so in the build directory, exporting only the
# ganglion_plugin entry point, linked against ganglion::runtime and
# ganglion::robotics (the robot model, kinematics and dynamics) and the
# component kit the standard components share (setpoints, model parameters,
# the controller skeletons).
ganglion_add_plugin(my_controllers SOURCES my_controller.cpp LIBS ganglion::component_kit)
