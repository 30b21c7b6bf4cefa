# Google Benchmark programs (Release builds); see bench/README.md.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(collision)
  add_subdirectory(ik)
  add_subdirectory(planner)
endif()
