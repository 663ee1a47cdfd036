// SPDX-License-Identifier: Apache-2.0
// Tests of the bit rows and their erosion, against cv::erode on random masks of odd sizes.
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "app/vision/bit_mask.h"
#include "tests/unit/support/reference_detector.h"

namespace rangefinder::vision {
namespace {

cv::Mat eroded(const cv::Mat& mask, int radius) {
    BitMask out, scratch;
    erode(BitMask::fromMat(mask), radius, out, scratch);
    return out.toMat();
}

TEST(AnErosion, RemovesThreePixelsFromEverySideWithThreeIterations) {
    cv::Mat mask = cv::Mat::zeros(60, 60, CV_8U);
    mask(cv::Rect(20, 20, 20, 20)).setTo(255);
    const cv::Mat e = eroded(mask, erosionRadius(3, 3));
    EXPECT_EQ(cv::countNonZero(e), 14 * 14);
    EXPECT_EQ(e.at<uchar>(23, 23), 255);
    EXPECT_EQ(e.at<uchar>(22, 22), 0);
}

TEST(AnErosion, KeepsABlobCutByTheBorderTouchingIt) {
    cv::Mat mask = cv::Mat::zeros(60, 70, CV_8U);
    mask(cv::Rect(0, 20, 20, 20)).setTo(255);
    mask(cv::Rect(50, 0, 20, 20)).setTo(255); // the top right corner
    const cv::Mat e = eroded(mask, 3);
    EXPECT_EQ(e.at<uchar>(30, 0), 255);
    EXPECT_EQ(e.at<uchar>(0, 69), 255);
    EXPECT_EQ(e.at<uchar>(0, 53), 255);
    EXPECT_EQ(e.at<uchar>(0, 52), 0);
}

TEST(AnErosion, OfRadiusZeroCopiesTheMask) {
    cv::Mat mask = cv::Mat::zeros(10, 10, CV_8U);
    mask.at<uchar>(5, 5) = 255;
    EXPECT_EQ(cv::countNonZero(eroded(mask, erosionRadius(0, 3))), 1);
    EXPECT_EQ(cv::countNonZero(eroded(mask, erosionRadius(4, 1))), 1);
}

TEST(AnErosionRadius, IsWhatRepeatedSquareErosionsAddUpTo) {
    EXPECT_EQ(erosionRadius(3, 3), 3);
    EXPECT_EQ(erosionRadius(2, 5), 4);
    EXPECT_EQ(erosionRadius(20, 15), 140);
    EXPECT_EQ(erosionRadius(0, 15), 0);
}

TEST(AnErosion, IsCvErodeOnRandomMasksOfEverySizeAcrossWordEdges) {
    std::mt19937 rng(15);
    for (int i = 0; i < 400; ++i) {
        const int width = i < 8 ? 60 + i : int(rng() % 300) + 1, height = int(rng() % 90) + 1;
        cv::Mat mask(height, width, CV_8U);
        cv::randu(mask, 0, 256);
        const int density = int(rng() % 256);
        mask = mask < density;
        const int iterations = int(rng() % 5), kernel = 2 * int(rng() % 4) + 1;
        const int radius = i % 50 == 0 ? 70 : erosionRadius(iterations, kernel); // past a word
        cv::Mat expected;
        test::erodeMask(mask, radius == 70 ? 35 : iterations, radius == 70 ? 3 : kernel, expected);
        ASSERT_EQ(cv::countNonZero(eroded(mask, radius) != expected), 0)
            << width << "x" << height << " radius " << radius;
    }
}

TEST(ABitMask, DrawsBackTheMaskItWasMadeFrom) {
    cv::Mat mask(7, 130, CV_8U);
    cv::randu(mask, 0, 2);
    mask *= 255;
    EXPECT_EQ(cv::countNonZero(BitMask::fromMat(mask).toMat() != mask), 0);
    EXPECT_THROW(BitMask::fromMat(cv::Mat(3, 3, CV_8UC3)), std::invalid_argument);
}

} // namespace
} // namespace rangefinder::vision
