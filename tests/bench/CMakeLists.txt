# SPDX-License-Identifier: Apache-2.0
# Benchmarks (Google Benchmark), label `bench`: the per-frame and per-reading costs that the
# half-second press-to-reading target depends on. ctest runs them briefly and prints medians.
find_package(benchmark REQUIRED)

add_executable(pipeline_bench pipeline_bench.cpp)
target_link_libraries(pipeline_bench PRIVATE rangefinder_vision rangefinder_ranging
    rangefinder_test_support benchmark::benchmark)
add_test(NAME pipeline_bench COMMAND pipeline_bench --benchmark_repetitions=5
         --benchmark_report_aggregates_only=true --benchmark_min_time=0.05)
set_tests_properties(pipeline_bench PROPERTIES LABELS bench)
