# A consumer of the installed package: proves find_package(ganglion) works
# from an install prefix with only the exported targets.
cmake_minimum_required(VERSION 3.25)
project(ganglion_consumer LANGUAGES CXX)
find_package(ganglion REQUIRED)
add_executable(ganglion_consumer main.cpp)
target_link_libraries(ganglion_consumer PRIVATE ganglion::runtime ganglion::robotics)
