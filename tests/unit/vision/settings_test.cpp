// SPDX-License-Identifier: Apache-2.0
// Tests of the vision settings' defaults and range checks.
#include <gtest/gtest.h>

#include "app/vision/settings.h"

namespace rangefinder::vision {
namespace {

TEST(TheVisionDefaults, AreTheThesisValuesButTheBrightnessFloor) {
    const VisionSettings s;
    EXPECT_EQ(s.red.hueLowMax, 10);
    EXPECT_EQ(s.red.hueHighMin, 160);
    EXPECT_EQ(s.red.hueHighMax, 179);
    EXPECT_EQ(s.red.satMin, 131);
    EXPECT_EQ(s.red.valMin, 40); // the thesis: 100, which loses the disc in a dim room
    EXPECT_EQ(s.red.valMax, 235);
    EXPECT_EQ(s.erodeIterations, 3);
    EXPECT_EQ(s.erodeKernelSize, 3);
    EXPECT_EQ(s.minAreaPx, 50);
    EXPECT_FALSE(validate(s));
}

TEST(AVisionSetting, WithCrossedLimitsIsRefused) {
    VisionSettings s;
    s.red.valMin = 240;
    ASSERT_TRUE(validate(s));
    EXPECT_NE(validate(s)->find("vision.val_min"), std::string::npos);
}

TEST(AVisionSetting, WithAnEvenKernelIsRefused) {
    VisionSettings s;
    s.erodeKernelSize = 4;
    ASSERT_TRUE(validate(s));
    EXPECT_NE(validate(s)->find("odd"), std::string::npos);
}

} // namespace
} // namespace rangefinder::vision
