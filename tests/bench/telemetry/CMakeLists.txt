# SPDX-License-Identifier: Apache-2.0
# Benchmarks of telemetry against a loopback Mosquitto: backlog drain and 50 devices at once.
find_package(benchmark REQUIRED)

add_executable(telemetry_bench telemetry_bench.cpp)
target_link_libraries(telemetry_bench PRIVATE rangefinder_telemetry rangefinder_test_broker benchmark::benchmark)
add_test(NAME telemetry_bench COMMAND telemetry_bench --benchmark_counters_tabular=true
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(telemetry_bench PROPERTIES LABELS "bench;mqtt")
