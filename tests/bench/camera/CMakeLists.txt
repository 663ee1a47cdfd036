# SPDX-License-Identifier: Apache-2.0
# Per-frame cost of the camera capture path and of dataset image files (Google Benchmark; ctest label bench).
find_package(benchmark REQUIRED)
add_executable(camera_bench camera_bench.cpp)
target_link_libraries(camera_bench PRIVATE rangefinder_camera rangefinder_fake_v4l2 rangefinder_log
    opencv_imgproc opencv_imgcodecs benchmark::benchmark_main)
target_compile_definitions(camera_bench PRIVATE
    RANGEFINDER_TEST_DATA_DIR="${RANGEFINDER_TEST_DATA_DIR}")
add_test(NAME camera_bench COMMAND camera_bench --benchmark_min_time=0.1)
set_tests_properties(camera_bench PROPERTIES LABELS bench)
