# Micro-benchmarks of the solver's hot kernels (Google Benchmark). Built with everything else so that CI compiles
# them; timings are never judged by a test. The one CTest entry is a smoke run at the smallest particle count,
# labelled benchmark (the default test run excludes that label).
find_package(benchmark REQUIRED)

add_executable(swesph_kernel_benchmarks
  dam_break_states.cpp
  neighbour_search_benchmark.cpp
  depth_iteration_benchmark.cpp
  accelerations_benchmark.cpp
  profile_interpolation_benchmark.cpp
  leapfrog_step_benchmark.cpp)
target_link_libraries(swesph_kernel_benchmarks PRIVATE swesph_core benchmark::benchmark benchmark::benchmark_main
  swesph_warnings)

if(SWESPH_BUILD_TESTS)
  add_test(NAME kernel_benchmarks_smoke
    COMMAND swesph_kernel_benchmarks --benchmark_filter=/1000$ --benchmark_min_time=0.01)
  set_tests_properties(kernel_benchmarks_smoke PROPERTIES LABELS benchmark)
endif()
