# SPDX-License-Identifier: Apache-2.0
# Shared test helpers: synthetic camera frames drawn in the tests, temporary folders.
add_library(rangefinder_test_support synth.cpp temp_dir.cpp)
target_link_libraries(rangefinder_test_support PUBLIC opencv_core opencv_imgproc)
