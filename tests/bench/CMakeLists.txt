# SPDX-License-Identifier: Apache-2.0
# Benchmarks (Google Benchmark), label `bench`: the per-frame and per-reading costs that the
# half-second press-to-reading target depends on. ctest runs them briefly and prints medians.
find_package(benchmark REQUIRED)

add_executable(pipeline_bench pipeline_bench.cpp)
target_link_libraries(pipeline_bench PRIVATE rangefinder_vision rangefinder_ranging
    rangefinder_test_support rangefinder_test_discs benchmark::benchmark)
add_test(NAME pipeline_bench COMMAND pipeline_bench --benchmark_repetitions=5
         --benchmark_report_aggregates_only=true --benchmark_min_time=0.05)
set_tests_properties(pipeline_bench PROPERTIES LABELS bench)

# The fused detector against the OpenCV reference and the seed's method (issue 15), printing
# the ratios of the medians; vision_instructions.sh counts instructions with callgrind.
add_executable(vision_bench vision_bench.cpp)
target_link_libraries(vision_bench PRIVATE rangefinder_vision rangefinder_camera
    rangefinder_test_support benchmark::benchmark)
target_compile_definitions(vision_bench PRIVATE
    RANGEFINDER_TEST_DATA_DIR="${RANGEFINDER_TEST_DATA_DIR}")
add_test(NAME vision_bench COMMAND vision_bench --benchmark_repetitions=3
         --benchmark_report_aggregates_only=true --benchmark_min_time=0.05)
set_tests_properties(vision_bench PROPERTIES LABELS bench)
