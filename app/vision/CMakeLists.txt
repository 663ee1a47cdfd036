# SPDX-License-Identifier: Apache-2.0
# Vision: a camera frame (BGR or YUYV) -> red mask -> the target blob and its sub-pixel edge;
# calibration chessboards' corners. Pure OpenCV functions.
add_library(rangefinder_vision settings.cpp red_mask.cpp target.cpp edge.cpp chessboard.cpp)
rangefinder_expose(rangefinder_vision)
target_link_libraries(rangefinder_vision PUBLIC rangefinder_core opencv_core opencv_imgproc
    PRIVATE opencv_calib3d)
