// SPDX-License-Identifier: Apache-2.0
// toBgr: BGR frames pass through, YUYV frames convert with the BT.601 colours; toYuyv back.
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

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

TEST(ToYuyv, PacksWhatToBgrUnpacksToAlmostTheSameColours) {
    cv::Mat bgr(6, 8, CV_8UC3);
    cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(256));
    bgr.col(0).copyTo(bgr.col(1)); // pairs of one colour keep it through the shared chroma
    Frame f;
    f.format = PixelFormat::Yuyv;
    f.image = toYuyv(bgr);
    ASSERT_EQ(f.image.type(), CV_8UC2);
    ASSERT_EQ(f.image.size(), bgr.size());
    const cv::Mat back = toBgr(f);
    for (int y = 0; y < bgr.rows; ++y)
        for (int c = 0; c < 3; ++c) // limited range and rounding: within a few codes
            EXPECT_NEAR(back.at<cv::Vec3b>(y, 0)[c], bgr.at<cv::Vec3b>(y, 0)[c], 4) << y;
}

TEST(ToYuyv, RefusesAnOddWidthOrAnotherType) {
    EXPECT_THROW(toYuyv(cv::Mat(2, 3, CV_8UC3)), std::invalid_argument);
    EXPECT_THROW(toYuyv(cv::Mat(2, 4, CV_8UC1)), std::invalid_argument);
}

} // namespace
} // namespace rangefinder::drivers
