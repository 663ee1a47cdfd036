# SPDX-License-Identifier: Apache-2.0
# Vision: a camera frame (BGR or YUYV) -> red mask -> the target blob and its sub-pixel edge;
# calibration chessboards' corners. Pure OpenCV functions.
add_library(rangefinder_vision settings.cpp red_mask.cpp target.cpp edge.cpp chessboard.cpp)
target_include_directories(rangefinder_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_vision PUBLIC opencv_core opencv_imgproc
    PRIVATE opencv_calib3d)
