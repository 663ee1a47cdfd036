// SPDX-License-Identifier: Apache-2.0
// Tests of the target stage on synthetic frames: area, centroid, border, roundness, choice.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/vision/target.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::vision {
namespace {

using core::PixelFormat;

using test::drawDisc;
using test::paper;

Detection detect(const cv::Mat& frame) {
    TargetDetector detector;
    return detector.detect(frame);
}

TEST(ADisc, IsMeasuredWithTheAreaLeftAfterErosion) {
    cv::Mat frame = paper();
    drawDisc(frame, {320.25, 240.5}, 80, test::kRuby);
    const Detection d = detect(frame);
    ASSERT_EQ(d.status, TargetStatus::Ok);
    // Three 3x3 erosions take three pixels off the radius; the anti-aliased rim, where
    // paper dilutes the red below S 131, takes about half a pixel more.
    const double expected = std::numbers::pi * 76.5 * 76.5;
    EXPECT_NEAR(d.blob->area, expected, 0.01 * expected);
    EXPECT_NEAR(d.blob->centroid.x, 320.25, 0.1);
    EXPECT_NEAR(d.blob->centroid.y, 240.5, 0.1);
    EXPECT_GT(d.blob->roundness, 0.95);
    EXPECT_FALSE(d.blob->touchesBorder);
    EXPECT_EQ(d.candidates, 1);
}

TEST(ADisc, AloneInTheFrameHasExactlyTheThesisWholeMaskArea) {
    cv::Mat frame = paper();
    drawDisc(frame, {300, 200}, 55.5, test::kRuby);
    TargetDetector detector;
    const Detection d = detector.detect(frame);
    ASSERT_EQ(d.status, TargetStatus::Ok);
    EXPECT_EQ(d.blob->area, cv::countNonZero(detector.erodedMask()));
    const cv::Moments m = cv::moments(detector.erodedMask(), true);
    EXPECT_EQ(d.blob->area, m.m00);
    EXPECT_NEAR(d.blob->centroid.x, m.m10 / m.m00, 1e-9);
    EXPECT_NEAR(d.blob->centroid.y, m.m01 / m.m00, 1e-9);
}

TEST(ADisc, GrowsInAreaAsItComesCloser) {
    double previous = 0;
    for (const double r : {20.0, 40.0, 60.0, 90.0, 120.0}) {
        cv::Mat frame = paper();
        drawDisc(frame, {320, 240}, r, test::kRuby);
        const Detection d = detect(frame);
        ASSERT_EQ(d.status, TargetStatus::Ok) << r;
        EXPECT_GT(d.blob->area, previous);
        previous = d.blob->area;
    }
}

TEST(ADiscCutByTheBorder, IsReportedCutOff) {
    cv::Mat frame = paper();
    drawDisc(frame, {30, 240}, 60, test::kRuby);
    const Detection d = detect(frame);
    EXPECT_EQ(d.status, TargetStatus::CutOff);
    ASSERT_TRUE(d.blob);
    EXPECT_TRUE(d.blob->touchesBorder);
}

TEST(ADiscJustInsideTheBorder, IsMeasured) {
    cv::Mat frame = paper();
    drawDisc(frame, {62, 240}, 60, test::kRuby);
    EXPECT_EQ(detect(frame).status, TargetStatus::Ok);
}

TEST(TwoDiscs, MeasureOnlyTheLargerOne) {
    cv::Mat alone = paper();
    drawDisc(alone, {400, 240}, 70, test::kRuby);
    cv::Mat both = alone.clone();
    drawDisc(both, {120, 120}, 20, test::kRuby);
    const Detection a = detect(alone), b = detect(both);
    ASSERT_EQ(b.status, TargetStatus::Ok);
    EXPECT_EQ(b.blob->area, a.blob->area);
    EXPECT_NEAR(b.blob->centroid.x, 400, 0.1);
    EXPECT_EQ(b.candidates, 2);
}

TEST(AnOrangeDisc, IsNoTarget) {
    cv::Mat frame = paper();
    drawDisc(frame, {320, 240}, 70, test::kOrange);
    const Detection d = detect(frame);
    EXPECT_EQ(d.status, TargetStatus::NoTarget);
    EXPECT_FALSE(d.blob);
}

TEST(ADarkRedShadow, IsNoTarget) {
    cv::Mat frame = paper();
    drawDisc(frame, {320, 240}, 70, test::kShadow);
    EXPECT_EQ(detect(frame).status, TargetStatus::NoTarget);
}

TEST(TheDiscInADimRoom, IsTheTarget) {
    cv::Mat frame = paper();
    drawDisc(frame, {320, 240}, 70, test::kDimRuby);
    EXPECT_EQ(detect(frame).status, TargetStatus::Ok);
}

TEST(AFrameWithNoRed, IsNoTarget) {
    const Detection d = detect(paper());
    EXPECT_EQ(d.status, TargetStatus::NoTarget);
    EXPECT_EQ(d.candidates, 0);
}

TEST(ARedSpeckBelowTheMinimumArea, IsIgnored) {
    cv::Mat frame = paper();
    drawDisc(frame, {320, 240}, 6, test::kRuby); // ~3 px radius after erosion: < 50 px
    EXPECT_EQ(detect(frame).status, TargetStatus::NoTarget);
}

TEST(ARedSquare, IsNotRound) {
    cv::Mat frame = paper();
    cv::rectangle(frame, cv::Rect(250, 170, 140, 140), test::kRuby, cv::FILLED);
    const Detection d = detect(frame);
    EXPECT_EQ(d.status, TargetStatus::NotRound);
    ASSERT_TRUE(d.blob);
    EXPECT_NEAR(d.blob->roundness, std::numbers::pi / 4, 0.03);
}

TEST(ARedSquareBesideADisc, LetsTheDiscBeMeasured) {
    cv::Mat frame = paper();
    cv::rectangle(frame, cv::Rect(40, 40, 200, 200), test::kRuby, cv::FILLED);
    drawDisc(frame, {480, 300}, 50, test::kRuby);
    const Detection d = detect(frame);
    ASSERT_EQ(d.status, TargetStatus::Ok);
    EXPECT_NEAR(d.blob->centroid.x, 480, 0.1);
}

TEST(ATiltedDisc, SeenAsAnEllipseIsStillRound) {
    cv::Mat frame = paper();
    cv::ellipse(frame, {320, 240}, {80, 60}, 20, 0, 360, test::kRuby, cv::FILLED, cv::LINE_AA);
    EXPECT_EQ(detect(frame).status, TargetStatus::Ok);
}

TEST(AYuyvFrame, IsMeasuredWithoutConversionByTheCaller) {
    cv::Mat frame = paper();
    drawDisc(frame, {300, 260}, 66, test::kRuby);
    TargetDetector detector;
    const Detection bgr = detector.detect(frame);
    const Detection yuyv = detector.detect(test::toYuyv(frame), PixelFormat::Yuyv);
    ASSERT_EQ(yuyv.status, TargetStatus::Ok);
    EXPECT_NEAR(yuyv.blob->area, bgr.blob->area, 0.01 * bgr.blob->area);
    EXPECT_NEAR(yuyv.blob->centroid.x, 300, 0.2);
}

TEST(AStatusWord, IsTheContractsVocabulary) {
    EXPECT_EQ(toString(TargetStatus::Ok), "ok");
    EXPECT_EQ(toString(TargetStatus::NoTarget), "no_target");
    EXPECT_EQ(toString(TargetStatus::CutOff), "target_cut_off");
    EXPECT_EQ(toString(TargetStatus::NotRound), "not_round");
}

} // namespace
} // namespace rangefinder::vision
