# SPDX-License-Identifier: Apache-2.0
# Unit tests of app/vision on frames drawn in the tests, and the property test holding the
# fused detector to the OpenCV reference on random frames (property_test.cpp says how many).
rangefinder_add_gtest(vision_test SOURCES red_mask_test.cpp red_table_test.cpp bit_mask_test.cpp
                      components_test.cpp target_test.cpp settings_test.cpp edge_test.cpp
                      chessboard_test.cpp
    LIBS rangefinder_vision rangefinder_test_support)
rangefinder_add_gtest(vision_property_test SOURCES property_test.cpp
    LIBS rangefinder_vision rangefinder_test_support)
rangefinder_add_gtest(vision_allocation_test SOURCES allocation_test.cpp
    LIBS rangefinder_vision rangefinder_test_support)
