// SPDX-License-Identifier: Apache-2.0
// Unit tests of the disc's pose from its image conic and of each camera's tilt correction.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/disc_pose.h"
#include "app/ranging/outline.h"
#include "tests/unit/support/tilted_disc.h"

namespace rangefinder::ranging {
namespace {

using test::blobOf;
using test::idealRig;
using test::imagedEdge;
using test::normalOf;

constexpr double kDeg = std::numbers::pi / 180;

// The pose of the two nearer the true normal.
DiscPose matching(const std::array<DiscPose, 2>& poses, const cv::Vec3d& normal) {
    return poses[0].normal.dot(normal) > poses[1].normal.dot(normal) ? poses[0] : poses[1];
}

TEST(DiscPoses, RecoverTheCentreAndNormalOfATiltedDiscOffTheAxis) {
    for (const auto& [yaw, pitch] : {std::pair{0.0, 0.0}, std::pair{45.0, 0.0},
                                     std::pair{0.0, 45.0}, std::pair{30.0, -20.0}}) {
        const cv::Vec3d centre(40, -25, 300), normal = normalOf(yaw, pitch);
        const auto conic = fitConic(imagedEdge(centre, normal, 41));
        ASSERT_TRUE(conic);
        const auto poses = discPoses(*conic);
        ASSERT_TRUE(poses) << yaw << "," << pitch;
        const DiscPose p = matching(*poses, normal);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(41 * p.centre[i], centre[i], 1e-6 * 300) << yaw << "," << pitch;
            EXPECT_NEAR(p.normal[i], normal[i], 1e-6) << yaw << "," << pitch;
        }
    }
}

TEST(DiscPoses, OfADiscFacingTheCameraAreOneAndTheSame) {
    const auto conic = fitConic(imagedEdge({0, 0, 250}, {0, 0, 1}, 41));
    ASSERT_TRUE(conic);
    const auto poses = discPoses(*conic);
    ASSERT_TRUE(poses);
    for (const DiscPose& p : *poses) {
        EXPECT_NEAR(41 * p.centre[2], 250, 1e-6);
        EXPECT_NEAR(p.normal[2], 1, 1e-9);
    }
}

TEST(DiscPoses, AreNoneForAConicThatIsNoEllipse) {
    // x^2 - y^2 - 0.01 = 0: a hyperbola; x^2 + y^2 + 1 = 0: no real points.
    EXPECT_FALSE(discPoses(cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -0.01)));
    EXPECT_FALSE(discPoses(cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, 1)));
    EXPECT_FALSE(ellipseArea(cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -0.01)));
    EXPECT_FALSE(ellipseArea(cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, 1)));
}

TEST(EllipseArea, IsPiABOfAnAxisAlignedEllipseAnywhere) {
    // (x - 3)^2 / 4 + (y + 1)^2 / 9 = 1, scaled by -7: area 6 pi.
    const double a = 1.0 / 4, c = 1.0 / 9;
    const cv::Matx33d conic = -7 * cv::Matx33d(a, 0, -3 * a, 0, c, c, -3 * a, c, 9 * a + c - 1);
    const auto area = ellipseArea(conic);
    ASSERT_TRUE(area);
    EXPECT_NEAR(*area, 6 * std::numbers::pi, 1e-9);
}

TEST(PairTilt, SaysTheTiltAndTheFaceOnRadiusOfEachCamera) {
    const StereoCalibration rig = idealRig();
    for (const auto& [yaw, pitch] :
         {std::pair{0.0, 0.0}, std::pair{45.0, 0.0}, std::pair{0.0, 30.0}, std::pair{15.0, 15.0}}) {
        const cv::Vec3d centre(40, 0, 300), normal = normalOf(yaw, pitch);
        const PairTilt t = pairTilt(blobOf(centre, normal, 0), blobOf(centre, normal, 80), rig);
        ASSERT_TRUE(t.left && t.right);
        const double tilt = std::acos(normal[2]) / kDeg;
        EXPECT_NEAR(t.left->tiltDeg, tilt, 0.05) << yaw << "," << pitch;
        EXPECT_NEAR(t.right->tiltDeg, tilt, 0.05) << yaw << "," << pitch;
        ASSERT_TRUE(t.tiltDeg());
        EXPECT_NEAR(*t.tiltDeg(), tilt, 0.05);
        // The face-on image: a circle of radius 41 / 300 (normalized); the ellipse's area from
        // the edge's own polygon.
        const auto conic = fitConic(imagedEdge(centre, normal, 41));
        const double equivalent = std::sqrt(*ellipseArea(*conic) / std::numbers::pi);
        EXPECT_NEAR(t.left->radiusScale * equivalent, 41.0 / 300, 1e-6) << yaw << "," << pitch;
        if (yaw == 0 && pitch == 0)
            EXPECT_NEAR(t.left->radiusScale, 1, 1e-7);
        else
            EXPECT_GT(t.left->radiusScale, 1.01);
    }
}

TEST(PairTilt, IsNothingForACameraWithoutAnEdge) {
    const StereoCalibration rig = idealRig();
    const vision::Blob none;
    const PairTilt t = pairTilt(blobOf({40, 0, 300}, normalOf(30, 0), 0), none, rig);
    ASSERT_TRUE(t.left);
    EXPECT_FALSE(t.right);
    // One camera alone: the tilt to its line of sight, which both poses share, and the mean
    // of their face-on radii.
    const cv::Vec3d centre(40, 0, 300), normal = normalOf(30, 0);
    EXPECT_NEAR(t.left->tiltDeg, std::acos(normal.dot(centre / cv::norm(centre))) / kDeg, 0.05);
    const PairTilt both = pairTilt(blobOf(centre, normal, 0), blobOf(centre, normal, 80), rig);
    EXPECT_NEAR(t.left->radiusScale, both.left->radiusScale, 0.002);
    EXPECT_FALSE(pairTilt(none, none, rig).tiltDeg());
}

} // namespace
} // namespace rangefinder::ranging
