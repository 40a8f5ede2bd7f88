# Command-line apps, demos and benchmarks.
if(GANGLION_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
