# The `ganglion` command line: a library (tests run it in-process) and the program.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_library(ganglion_cli STATIC cli.cpp describe.cpp plot.cpp)
target_include_directories(ganglion_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Commands of plugins (`monitor`, from the DDS plugin) are found at run time:
# the program links neither Cyclone DDS nor MuJoCo.
target_link_libraries(ganglion_cli PUBLIC ganglion::runtime PRIVATE Boost::program_options)
ganglion_strict_warnings(ganglion_cli)

add_executable(ganglion main.cpp)
target_link_libraries(ganglion PRIVATE ganglion_cli)
ganglion_strict_warnings(ganglion)
install(TARGETS ganglion RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
