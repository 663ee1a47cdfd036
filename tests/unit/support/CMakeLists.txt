# SPDX-License-Identifier: Apache-2.0
# Shared test helpers: synthetic camera frames drawn in the tests, temporary folders, child
# processes, the OpenCV reference detector the fused one is held to.
add_library(rangefinder_test_support synth.cpp temp_dir.cpp child_process.cpp
            reference_detector.cpp detection_diff.cpp)
target_link_libraries(rangefinder_test_support PUBLIC rangefinder_vision
    rangefinder_frame_convert opencv_core opencv_imgproc)
# Built as the vision library is (app/vision/CMakeLists.txt): no multiply-add contraction, so
# the reference and the product agree to the bit on arm64 too.
set_source_files_properties(reference_detector.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# A disc turned in front of an ideal rig (exact edges), for the pose tests and the ranging
# benchmark.
add_library(rangefinder_test_discs tilted_disc.cpp)
target_link_libraries(rangefinder_test_discs PUBLIC rangefinder_ranging rangefinder_vision
    PRIVATE opencv_imgproc)

# Encoded images and hostile edits of them. Apart, so that only the tests using it load
# imgcodecs (with its ~140 libraries every test process would start slower).
find_package(ZLIB REQUIRED)
add_library(rangefinder_test_images image_bytes.cpp)
target_link_libraries(rangefinder_test_images PUBLIC opencv_core PRIVATE opencv_imgcodecs ZLIB::ZLIB)
