// SPDX-License-Identifier: Apache-2.0
// Unit tests of the stereo calibration on exactly projected chessboard corners: what it
// recovers, and the sets it refuses with the reason.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "app/ranging/stereo_calibration.h"

namespace rangefinder::ranging {
namespace {

const cv::Size kPattern{9, 6};
constexpr double kSquareMm = 25;
const cv::Matx33d kCamera{560, 0, 320, 0, 560, 240, 0, 0, 1};

// The corners of a board turned by yaw and pitch (degrees) about its centre at z mm, as the
// left camera and a right camera 80 mm to its right see them.
BoardView view(double yawDeg, double pitchDeg, double zMm) {
    std::vector<cv::Point3d> board;
    for (int r = 0; r < kPattern.height; ++r)
        for (int c = 0; c < kPattern.width; ++c)
            board.emplace_back(c * kSquareMm, r * kSquareMm, 0);
    const double k = std::numbers::pi / 180;
    cv::Matx33d rot;
    cv::Rodrigues(cv::Vec3d(pitchDeg * k, yawDeg * k, 0), rot);
    const cv::Vec3d centre(4 * kSquareMm, 2.5 * kSquareMm, 0);
    const cv::Vec3d t = cv::Vec3d(0, 0, zMm) - rot * centre;
    cv::Vec3d rvec;
    cv::Rodrigues(rot, rvec);
    BoardView v;
    for (auto [side, tx] : {std::pair{&v.left, 40.0}, std::pair{&v.right, -40.0}}) {
        std::vector<cv::Point2d> px;
        cv::projectPoints(board, rvec, t + cv::Vec3d(tx, 0, 0), kCamera, cv::noArray(), px);
        for (const auto& p : px)
            side->emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    return v;
}

std::vector<BoardView> tiltedViews() {
    std::vector<BoardView> v;
    for (const auto& [yaw, pitch, z] : {std::tuple{0.0, 0.0, 450.0},
                                        {30, 0, 500},
                                        {-30, 0, 500},
                                        {0, 30, 500},
                                        {0, -30, 500},
                                        {20, 20, 600},
                                        {-20, -20, 600},
                                        {25, -15, 700},
                                        {-15, 25, 700}})
        v.push_back(view(yaw, pitch, z));
    return v;
}

TEST(CalibratingAStereoRig, RecoversTheFocalLengthAndBaselineOfExactCorners) {
    const auto cal = calibrateStereo(tiltedViews(), kPattern, kSquareMm, {640, 480});
    ASSERT_TRUE(cal) << cal.error();
    EXPECT_NEAR(cal->left.fx(), 560, 0.5);
    EXPECT_NEAR(cal->right.fy(), 560, 0.5);
    EXPECT_NEAR(cal->baselineMm(), 80, 0.05);
    EXPECT_NEAR(cal->translationMm[0], -80, 0.05);
    EXPECT_LT(cal->rmsStereoPx, 0.01);
    EXPECT_EQ(cal->views, 9);
}

TEST(CalibratingAStereoRig, RefusesTooFewViews) {
    auto views = tiltedViews();
    views.resize(kMinStereoViews - 1);
    const auto cal = calibrateStereo(views, kPattern, kSquareMm, {640, 480});
    ASSERT_FALSE(cal);
    EXPECT_NE(cal.error().find("7 pair(s)"), std::string::npos) << cal.error();
}

TEST(CalibratingAStereoRig, RefusesBoardsThatAreAllFrontoParallel) {
    std::vector<BoardView> views;
    for (double z = 400; z < 850; z += 50)
        views.push_back(view(0, 0, z));
    const auto cal = calibrateStereo(views, kPattern, kSquareMm, {640, 480});
    ASSERT_FALSE(cal);
    EXPECT_NE(cal.error().find("fronto-parallel"), std::string::npos) << cal.error();
}

TEST(CalibratingAStereoRig, RefusesCornersOfAnotherPattern) {
    const auto cal = calibrateStereo(tiltedViews(), {6, 9}, kSquareMm, {640, 480});
    EXPECT_FALSE(cal);
}

} // namespace
} // namespace rangefinder::ranging
