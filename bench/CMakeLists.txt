# Google Benchmark programs: the band kernels and one time step of the etalon. The end-to-end
# measurement with phases and baselines is `catenary-cli bench`.
find_package(benchmark REQUIRED)
add_executable(catenary-kernel-bench KernelBenchmarks.cpp)
target_link_libraries(catenary-kernel-bench PRIVATE Catenary::core catenary_warnings benchmark::benchmark)
target_compile_definitions(catenary-kernel-bench PRIVATE CATENARY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CATENARY_BUILD_TESTS)
  # Smoke run (no timing is asserted): the program works and every benchmark completes.
  add_test(NAME bench.kernels.smoke
           COMMAND catenary-kernel-bench --benchmark_min_time=0.01 --benchmark_filter=Band)
  set_tests_properties(bench.kernels.smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()
