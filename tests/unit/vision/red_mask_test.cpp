// SPDX-License-Identifier: Apache-2.0
// Tests of the colour rule: HSV conversion, the two red bands, YUYV input, bad frames.
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/vision/red_mask.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::vision {
namespace {

using core::PixelFormat;

// One pixel of the given HSV colour, through the BGR a camera would deliver.
bool isRed(int h, int s, int v, const RedThreshold& red = {}) {
    cv::Mat hsvPixel(1, 1, CV_8UC3, cv::Scalar(h, s, v)), bgr, hsv, mask, scratch;
    cv::cvtColor(hsvPixel, bgr, cv::COLOR_HSV2BGR);
    toHsv(bgr, PixelFormat::Bgr, hsv, scratch);
    redMask(hsv, red, mask, scratch);
    return mask.at<uchar>(0, 0) == 255;
}

TEST(ARedMask, KeepsBothHueBandsAroundZero) {
    EXPECT_TRUE(isRed(2, 200, 150));
    EXPECT_TRUE(isRed(9, 200, 150));
    EXPECT_TRUE(isRed(165, 200, 150));
    EXPECT_TRUE(isRed(178, 200, 150));
}

TEST(ARedMask, RejectsHuesBetweenTheBands) {
    EXPECT_FALSE(isRed(16, 220, 200));  // orange
    EXPECT_FALSE(isRed(60, 220, 200));  // green
    EXPECT_FALSE(isRed(120, 220, 200)); // blue
    EXPECT_FALSE(isRed(150, 220, 200)); // magenta
}

TEST(ARedMask, RejectsShadowsGlareAndPaleColours) {
    EXPECT_FALSE(isRed(175, 200, 30));  // too dark: V < 40, noise decides H and S
    EXPECT_TRUE(isRed(175, 200, 80));   // a dim room (the thesis' V >= 100 lost it)
    EXPECT_FALSE(isRed(175, 200, 245)); // glare: V > 235
    EXPECT_FALSE(isRed(175, 100, 200)); // pink: S < 131
}

TEST(ARedMask, TakesItsLimitsFromTheSettings) {
    RedThreshold wide;
    wide.valMin = 20;
    EXPECT_TRUE(isRed(175, 200, 30, wide));
    RedThreshold thesis;
    thesis.valMin = 100;
    EXPECT_FALSE(isRed(175, 200, 80, thesis));
    RedThreshold narrow;
    narrow.hueLowMax = 5;
    EXPECT_FALSE(isRed(8, 200, 150, narrow));
}

TEST(ARedMask, FindsTheRubyTargetColour) {
    cv::Mat frame = test::paper({64, 48});
    frame.setTo(test::kRuby);
    cv::Mat hsv, mask, scratch;
    toHsv(frame, PixelFormat::Bgr, hsv, scratch);
    redMask(hsv, {}, mask, scratch);
    EXPECT_EQ(cv::countNonZero(mask), 64 * 48);
}

TEST(AYuyvFrame, GivesTheSameMaskAsTheBgrFrameItWasMadeFrom) {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 60, test::kRuby);
    cv::Mat hsv, bgrMask, yuyvMask, scratch;
    toHsv(frame, PixelFormat::Bgr, hsv, scratch);
    redMask(hsv, {}, bgrMask, scratch);
    toHsv(test::toYuyv(frame), PixelFormat::Yuyv, hsv, scratch);
    redMask(hsv, {}, yuyvMask, scratch);
    // Chroma is shared by two pixels, so only the edge may differ.
    const int bgrArea = cv::countNonZero(bgrMask);
    EXPECT_NEAR(cv::countNonZero(yuyvMask), bgrArea, 0.01 * bgrArea);
}

TEST(AFrameOfTheWrongType, IsRefused) {
    cv::Mat hsv, scratch;
    EXPECT_THROW(toHsv(cv::Mat(4, 4, CV_8UC1), PixelFormat::Bgr, hsv, scratch),
                 std::invalid_argument);
    EXPECT_THROW(toHsv(cv::Mat(4, 4, CV_8UC3), PixelFormat::Yuyv, hsv, scratch),
                 std::invalid_argument);
    EXPECT_THROW(toHsv(cv::Mat(), PixelFormat::Bgr, hsv, scratch), std::invalid_argument);
    EXPECT_THROW(toHsv(cv::Mat(4, 5, CV_8UC2), PixelFormat::Yuyv, hsv, scratch),
                 std::invalid_argument);
}

} // namespace
} // namespace rangefinder::vision
