// SPDX-License-Identifier: Apache-2.0
// toBgr: BGR frames pass through, YUYV frames convert with the BT.601 colours.
#include <gtest/gtest.h>

#include "drivers/camera/frame_convert.h"

namespace rangefinder::drivers {
namespace {

using core::PixelFormat;

TEST(ToBgr, HandsBackABgrFramesOwnPixels) {
    Frame f;
    f.image = cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
    const cv::Mat bgr = toBgr(f);
    EXPECT_EQ(bgr.data, f.image.data);
}

TEST(ToBgr, ConvertsYuyvGreyAndRed) {
    Frame f;
    f.format = PixelFormat::Yuyv;
    f.image = cv::Mat(2, 4, CV_8UC2, cv::Scalar(128, 128)); // Y=128, U=V=128: grey
    f.image.at<cv::Vec2b>(1, 0) = {81, 90};                 // Y, U of a red pair (BT.601)
    f.image.at<cv::Vec2b>(1, 1) = {81, 240};                // Y, V
    const cv::Mat bgr = toBgr(f);
    ASSERT_EQ(bgr.type(), CV_8UC3);
    ASSERT_EQ(bgr.size(), cv::Size(4, 2));
    const cv::Vec3b grey = bgr.at<cv::Vec3b>(0, 0);
    EXPECT_NEAR(grey[0], 128, 2);
    EXPECT_NEAR(grey[1], 128, 2);
    EXPECT_NEAR(grey[2], 128, 2);
    const cv::Vec3b red = bgr.at<cv::Vec3b>(1, 0);
    EXPECT_GT(red[2], 200);
    EXPECT_LT(red[1], 60);
    EXPECT_LT(red[0], 60);
}

} // namespace
} // namespace rangefinder::drivers
