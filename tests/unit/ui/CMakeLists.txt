# SPDX-License-Identifier: Apache-2.0
# Unit tests of ui: the screens' text and the press gestures.
rangefinder_add_gtest(ui_test SOURCES screens_test.cpp gestures_test.cpp glyphs_test.cpp
    LIBS rangefinder_ui)
