# SPDX-License-Identifier: Apache-2.0
# Unit tests of app/vision on frames drawn in the tests.
rangefinder_add_gtest(vision_test SOURCES red_mask_test.cpp target_test.cpp settings_test.cpp
                      edge_test.cpp chessboard_test.cpp
    LIBS rangefinder_vision rangefinder_test_support)
