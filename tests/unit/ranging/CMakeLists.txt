# SPDX-License-Identifier: Apache-2.0
# Unit tests of app/ranging: the cubic solver, the thesis' tables, statistics, readings, area
# fits, fusion, the stereo calibration, outlines.
rangefinder_add_gtest(ranging_test
    SOURCES polynomial_test.cpp area_cubic_model_test.cpp statistics_test.cpp reading_test.cpp
            status_test.cpp area_fit_test.cpp fused_model_test.cpp stereo_calibration_test.cpp
            outline_test.cpp consistency_test.cpp disc_pose_test.cpp
    LIBS rangefinder_ranging rangefinder_test_discs opencv_calib3d)
