# SPDX-License-Identifier: Apache-2.0
# Ranging: blob measurements -> distance (models behind an interface: the thesis' cubic, fitted
# area models, stereo triangulation, their fusion), calibration fits, object size, statistics.
add_library(rangefinder_ranging status.cpp consistency.cpp polynomial.cpp model.cpp area_source.cpp disc_pose.cpp
            area_cubic_model.cpp
            area_pinhole_model.cpp area_fit.cpp stereo_calibration.cpp stereo_model.cpp
            fused_model.cpp outline.cpp statistics.cpp reading.cpp pair_meter.cpp)
rangefinder_expose(rangefinder_ranging)
target_link_libraries(rangefinder_ranging PUBLIC rangefinder_core rangefinder_vision tl::expected
    PRIVATE rangefinder_log opencv_imgproc opencv_calib3d)
