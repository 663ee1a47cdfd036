// SPDX-License-Identifier: Apache-2.0
// Tests of finding a calibration chessboard's inner corners to a fraction of a pixel.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "app/vision/chessboard.h"

namespace rangefinder::vision {
namespace {

// A 10 x 7 square board (9 x 6 inner corners) of 30 px squares with its first inner corner
// at `origin`, on white.
cv::Mat board(cv::Point2i origin) {
    cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
    for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 10; ++c)
            if ((r + c) % 2 == 0)
                cv::rectangle(frame,
                              cv::Rect(origin.x + (c - 1) * 30, origin.y + (r - 1) * 30, 30, 30),
                              cv::Scalar(0, 0, 0), cv::FILLED);
    return frame;
}

TEST(AChessboard, HasEveryInnerCornerFoundWhereItWasDrawn) {
    const auto corners = findChessboard(board({150, 120}), {9, 6});
    ASSERT_TRUE(corners);
    ASSERT_EQ(corners->size(), 54u);
    // Every corner lies on the 30 px grid through the first one (the order may start at
    // either end of the board).
    for (const auto& p : *corners) {
        const double gx = (p.x - 150) / 30, gy = (p.y - 120) / 30;
        EXPECT_NEAR(gx, std::round(gx), 0.02);
        EXPECT_NEAR(gy, std::round(gy), 0.02);
    }
}

TEST(AChessboard, IsNotFoundWithTheWrongPatternSize) {
    EXPECT_FALSE(findChessboard(board({150, 120}), {7, 5}));
}

TEST(AChessboard, IsNotFoundInABlankFrame) {
    EXPECT_FALSE(findChessboard(cv::Mat(480, 640, CV_8UC1, cv::Scalar(200)), {9, 6}));
}

} // namespace
} // namespace rangefinder::vision
