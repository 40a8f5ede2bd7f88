# Google Benchmark executables. Each compares ganglion against its peer in the
# same binary and run; the ratio reporter prints ganglion/peer medians.
find_package(benchmark REQUIRED)

add_library(ganglion_bench_support STATIC ratio_reporter.cpp bench_main.cpp)
target_include_directories(ganglion_bench_support PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(ganglion_bench_support PUBLIC benchmark::benchmark Threads::Threads)
ganglion_strict_warnings(ganglion_bench_support)

# ganglion_add_benchmark(NAME <name> SOURCES <files...> LIBS <targets...>)
function(ganglion_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ganglion_bench_support ${B_LIBS})
  ganglion_strict_warnings(${B_NAME})
endfunction()

ganglion_add_benchmark(NAME trajectory_bench SOURCES trajectory_bench.cpp LIBS ganglion::robotics)
