// SPDX-License-Identifier: Apache-2.0
// Tests of the sub-pixel edge of the un-eroded target and of an any-shape target.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "app/vision/target.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::vision {
namespace {

TEST(TheSubpixelEdge, OfADiscIsACircleAboutItsCentreOutsideTheErodedBlob) {
    cv::Mat frame = test::paper();
    const cv::Point2d centre{320.3125, 240.625}; // on drawDisc's 1/16 px grid
    test::drawDisc(frame, centre, 60, test::kRuby);
    TargetDetector detector;
    const Detection d = detector.detect(frame);
    ASSERT_EQ(d.status, TargetStatus::Ok);
    ASSERT_GT(d.blob->edge.size(), 200u);
    ASSERT_EQ(d.blob->edgeNormals.size(), d.blob->edge.size());
    const cv::RotatedRect ellipse = cv::fitEllipse(d.blob->edge);
    EXPECT_NEAR(ellipse.center.x, centre.x, 0.03);
    EXPECT_NEAR(ellipse.center.y, centre.y, 0.03);
    std::vector<double> radii;
    for (std::size_t i = 0; i < d.blob->edge.size(); ++i) {
        const cv::Point2d p(d.blob->edge[i]);
        radii.push_back(std::hypot(p.x - centre.x, p.y - centre.y));
        // The normal points out of the disc.
        const cv::Point2d n(d.blob->edgeNormals[i]);
        EXPECT_GT(n.dot((p - centre) * (1 / radii.back())), 0.9);
    }
    const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
    EXPECT_LT(*hi - *lo, 0.6);
    // Not the eroded blob's edge (three pixels in); OpenCV blends its anti-aliased rim in
    // sRGB, so the linear-light halfway line lies a little outside the drawn radius.
    EXPECT_GT(*lo, 59.5);
    EXPECT_LT(*hi, 61.5);
    EXPECT_TRUE(d.blob->round);
}

// White paper at twice the exposure clips at code 255: its level, halfway to which the edge
// lies, is then unknown, and the edge says how much of its surroundings was clipped.
TEST(TheSubpixelEdge, SaysHowMuchOfTheSurroundingsTheSensorClipped) {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 60, test::kRuby);
    TargetDetector detector;
    const Detection unclipped = detector.detect(frame);
    ASSERT_EQ(unclipped.status, TargetStatus::Ok);
    EXPECT_EQ(unclipped.blob->edgeClippedShare, 0.0f);
    cv::Mat bright = frame.clone();
    cv::rectangle(bright, cv::Rect(0, 0, 320, 480), cv::Scalar::all(255), cv::FILLED);
    test::drawDisc(bright, {320, 240}, 60, test::kRuby); // the left half of the paper clipped
    const Detection clipped = detector.detect(bright);
    ASSERT_EQ(clipped.status, TargetStatus::Ok);
    EXPECT_GT(clipped.blob->edgeClippedShare, 0.3f);
    EXPECT_LT(clipped.blob->edgeClippedShare, 0.7f);
}

TEST(TheSubpixelEdge, IsNotFittedWhenTheSettingsTurnItOff) {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 60, test::kRuby);
    VisionSettings settings;
    settings.subpixelEdge = false;
    TargetDetector detector(settings);
    const Detection d = detector.detect(frame);
    ASSERT_EQ(d.status, TargetStatus::Ok);
    EXPECT_TRUE(d.blob->edge.empty());
}

TEST(AnAnyShapeTarget, MeasuresABoardTheDiscSettingsCallNotRound) {
    cv::Mat frame = test::paper();
    cv::rectangle(frame, cv::Rect(200, 220, 240, 30), test::kRuby, cv::FILLED);
    TargetDetector disc;
    EXPECT_EQ(disc.detect(frame).status, TargetStatus::NotRound);
    VisionSettings settings;
    settings.targetShape = TargetShape::Any;
    TargetDetector any(settings);
    const Detection d = any.detect(frame);
    ASSERT_EQ(d.status, TargetStatus::Ok);
    EXPECT_FALSE(d.blob->round);
    float minX = 1e9f, maxX = -1e9f;
    for (const auto& p : d.blob->edge) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
    }
    // Pixels 200..439 are red: the halfway line is half a pixel outside their centres.
    EXPECT_NEAR(minX, 199.5, 0.2);
    EXPECT_NEAR(maxX, 439.5, 0.2);
}

} // namespace
} // namespace rangefinder::vision
