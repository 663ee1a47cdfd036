# SPDX-License-Identifier: Apache-2.0
# Shared test helpers: synthetic camera frames drawn in the tests, temporary folders, the
# OpenCV reference detector the fused one is held to.
add_library(rangefinder_test_support synth.cpp temp_dir.cpp reference_detector.cpp
            detection_diff.cpp)
target_include_directories(rangefinder_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_test_support PUBLIC rangefinder_vision opencv_core
    opencv_imgproc)
