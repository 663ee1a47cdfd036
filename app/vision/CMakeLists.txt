# SPDX-License-Identifier: Apache-2.0
# Vision: a camera frame (BGR or YUYV) -> red bits (through a table made from the OpenCV colour
# rule) -> eroded bit rows -> labelled runs -> the target blob and its sub-pixel edge;
# calibration chessboards' corners.
add_library(rangefinder_vision settings.cpp red_mask.cpp red_table.cpp bit_mask.cpp
            components.cpp target.cpp detector.cpp edge.cpp chessboard.cpp)
rangefinder_expose(rangefinder_vision)
target_link_libraries(rangefinder_vision PUBLIC rangefinder_core opencv_core opencv_imgproc
    PRIVATE opencv_calib3d)
