# SPDX-License-Identifier: Apache-2.0
# Vision: a camera frame (BGR or YUYV) -> red bits (through a table made from the OpenCV colour
# rule) -> eroded bit rows -> labelled runs -> the target blob and its sub-pixel edge;
# calibration chessboards' corners.
add_library(rangefinder_vision settings.cpp red_mask.cpp red_table.cpp bit_mask.cpp
            components.cpp target.cpp detector.cpp edge.cpp chessboard.cpp)
rangefinder_expose(rangefinder_vision)
target_link_libraries(rangefinder_vision PUBLIC rangefinder_core opencv_core opencv_imgproc
    PRIVATE opencv_calib3d)
# No fused multiply-add contraction (GCC's default for C++ on arm64): a frame gives the same
# doubles on the Pi as on amd64, and the same as the tests' independent reference, which is
# built alike (tests/unit/support).
target_compile_options(rangefinder_vision PRIVATE -ffp-contract=off)
