// SPDX-License-Identifier: Apache-2.0
// Tests of run-length labelling against connectedComponentsWithStats: order, sums, pixels.
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "app/vision/components.h"

namespace rangefinder::vision {
namespace {

// Checks every component of `mask` against OpenCV's, exactly, in OpenCV's label order.
void expectOpenCvComponents(const cv::Mat& mask) {
    ComponentLabeller labeller;
    labeller.label(BitMask::fromMat(mask));
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S,
                                                       cv::CCL_DEFAULT);
    ASSERT_EQ(int(labeller.components().size()), count - 1);
    cv::Mat drawn;
    for (int i = 0; i + 1 < count; ++i) {
        const ComponentStats& c = labeller.components()[i];
        EXPECT_EQ(c.area, stats.at<int>(i + 1, cv::CC_STAT_AREA)) << i;
        EXPECT_EQ(c.centroid.x, centroids.at<double>(i + 1, 0)) << i;
        EXPECT_EQ(c.centroid.y, centroids.at<double>(i + 1, 1)) << i;
        EXPECT_EQ(c.box, cv::Rect(stats.at<int>(i + 1, cv::CC_STAT_LEFT),
                                  stats.at<int>(i + 1, cv::CC_STAT_TOP),
                                  stats.at<int>(i + 1, cv::CC_STAT_WIDTH),
                                  stats.at<int>(i + 1, cv::CC_STAT_HEIGHT)))
            << i;
        const cv::Rect roi =
            (c.box + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, mask.cols, mask.rows);
        labeller.draw(i, roi, drawn);
        ASSERT_EQ(cv::countNonZero(drawn != (labels(roi) == i + 1)), 0) << i;
    }
}

TEST(TheLabeller, JoinsPixelsThatMeetOnlyAtACorner) {
    cv::Mat mask = cv::Mat::zeros(4, 4, CV_8U);
    mask.at<uchar>(1, 1) = mask.at<uchar>(2, 2) = mask.at<uchar>(0, 2) = 255; // (row, column)
    ComponentLabeller labeller;
    labeller.label(BitMask::fromMat(mask));
    ASSERT_EQ(labeller.components().size(), 1u);
    EXPECT_EQ(labeller.components()[0].area, 3);
    expectOpenCvComponents(mask);
}

TEST(TheLabeller, KeepsApartRunsOfTwoRowsOneColumnApart) {
    cv::Mat mask = cv::Mat::zeros(2, 9, CV_8U);
    mask(cv::Rect(0, 0, 3, 1)).setTo(255); // columns 0..2
    mask(cv::Rect(4, 1, 3, 1)).setTo(255); // columns 4..6: 3 is empty in both rows
    ComponentLabeller labeller;
    labeller.label(BitMask::fromMat(mask));
    EXPECT_EQ(labeller.components().size(), 2u);
    mask.at<uchar>(1, 3) = 255; // now (2, 0) and (3, 1) meet at a corner
    labeller.label(BitMask::fromMat(mask));
    EXPECT_EQ(labeller.components().size(), 1u);
    expectOpenCvComponents(mask);
}

TEST(TheLabeller, OrdersComponentsAsOpenCvLabelsThem) {
    // A component whose first pixel is in the second row of a 2 x 2 block row, left of one
    // that starts in the first row: OpenCV's block scan labels the left one first.
    cv::Mat mask = cv::Mat::zeros(6, 20, CV_8U);
    mask(cv::Rect(15, 0, 3, 3)).setTo(255);
    mask(cv::Rect(1, 1, 3, 3)).setTo(255);
    ComponentLabeller labeller;
    labeller.label(BitMask::fromMat(mask));
    ASSERT_EQ(labeller.components().size(), 2u);
    EXPECT_EQ(labeller.components()[0].box.x, 1);
    expectOpenCvComponents(mask);
}

TEST(TheLabeller, IsConnectedComponentsWithStatsOnRandomMasks) {
    std::mt19937 rng(15);
    for (int i = 0; i < 300; ++i) {
        const int width = int(rng() % 260) + 1, height = int(rng() % 120) + 1;
        cv::Mat noise(height, width, CV_8U), mask;
        cv::randu(noise, 0, 256);
        const int density = i % 3 == 0 ? 250 : int(rng() % 256);
        mask = noise < density;
        if (i % 4 == 0) // blobs rather than specks
            cv::erode(mask, mask, cv::Mat());
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        expectOpenCvComponents(mask);
    }
}

TEST(TheLabeller, FindsNothingInAnEmptyMaskAndOneComponentInAFullOne) {
    ComponentLabeller labeller;
    labeller.label(BitMask::fromMat(cv::Mat::zeros(5, 70, CV_8U)));
    EXPECT_TRUE(labeller.components().empty());
    labeller.label(BitMask::fromMat(cv::Mat(5, 70, CV_8U, cv::Scalar(255))));
    ASSERT_EQ(labeller.components().size(), 1u);
    EXPECT_EQ(labeller.components()[0].area, 350);
    EXPECT_EQ(labeller.components()[0].box, cv::Rect(0, 0, 70, 5));
}

} // namespace
} // namespace rangefinder::vision
