# SPDX-License-Identifier: Apache-2.0
# Benchmark of the history store: append latency with synchronous=FULL on the build disk.
find_package(benchmark REQUIRED)

add_executable(history_bench history_bench.cpp)
target_link_libraries(history_bench PRIVATE rangefinder_history benchmark::benchmark)

add_test(NAME history_append_bench COMMAND history_bench --benchmark_counters_tabular=true
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(history_append_bench PROPERTIES LABELS bench)
