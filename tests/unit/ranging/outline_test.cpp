// SPDX-License-Identifier: Apache-2.0
// Unit tests of the target's outline: the convex hull, the paper's corner merge (its eq. 1) and
// alignment, circles and centroids.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/outline.h"

namespace rangefinder::ranging {
namespace {

// Points every `step` along the sides of a w x h rectangle centred on the origin.
std::vector<cv::Point2d> rectangleEdge(double w, double h, double step = 0.5) {
    std::vector<cv::Point2d> p;
    for (double x = -w / 2; x <= w / 2; x += step) {
        p.emplace_back(x, -h / 2);
        p.emplace_back(x, h / 2);
    }
    for (double y = -h / 2 + step; y < h / 2; y += step) {
        p.emplace_back(-w / 2, y);
        p.emplace_back(w / 2, y);
    }
    return p;
}

TEST(TheConvexHull, KeepsOnlyTheCornersOfASquareWithPointsInside) {
    const std::vector<cv::Point2d> p{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}, {2, 7}, {5, 0}};
    const auto hull = convexHull(p);
    EXPECT_EQ(hull.size(), 4u); // (5, 0) is collinear, dropped
}

TEST(ThePolygonCentroid, IsTheAreaCentreNotTheVertexMean) {
    // A triangle's area centroid equals its vertex mean; a trapezoid's does not.
    const std::vector<cv::Point2d> trapezoid{{0, 0}, {4, 0}, {3, 2}, {1, 2}};
    const cv::Point2d c = polygonCentroid(trapezoid);
    EXPECT_NEAR(c.x, 2, 1e-12);
    EXPECT_NEAR(c.y, 2.0 * (1 + 2 * 0.5) / (3 * (1 + 0.5)), 1e-12); // h (a + 2b) / 3 (a + b)
}

TEST(TheMergeDistance, IsTheRootOfHeightTimesWidthOverFifteen) {
    const auto p = rectangleEdge(120, 30);
    EXPECT_NEAR(mergeDistance(p), std::sqrt(120.0 * 30.0) / 15, 1e-9);
}

TEST(ThePapersPolygon, OfARectanglesEdgeHasItsFourCorners) {
    const auto p = rectangleEdge(120, 30);
    const auto polygon = paperPolygon(p, mergeDistance(p));
    ASSERT_EQ(polygon.size(), 4u);
    for (const auto& v : polygon) {
        EXPECT_NEAR(std::abs(v.x), 60, 2);
        EXPECT_NEAR(std::abs(v.y), 15, 2);
    }
}

TEST(TheOutlinePolygon, PutsTheVerticesBackOnTheCorners) {
    // Corners rounded off by 3 px, as a blurred threshold leaves them.
    std::vector<cv::Point2d> p;
    for (const auto& q : rectangleEdge(120, 30))
        if (!(std::abs(q.x) > 57 && std::abs(q.y) > 12))
            p.push_back(q);
    const auto polygon = outlinePolygon(p, {});
    ASSERT_EQ(polygon.size(), 4u);
    for (const auto& v : polygon) {
        EXPECT_NEAR(std::abs(v.x), 60, 0.05);
        EXPECT_NEAR(std::abs(v.y), 15, 0.05);
    }
}

TEST(ACircleFit, RecoversTheCentreAndRadius) {
    std::vector<cv::Point2d> p;
    for (int i = 0; i < 36; ++i) {
        const double a = i * std::numbers::pi / 18;
        p.emplace_back(3 + 20 * std::cos(a), -4 + 20 * std::sin(a));
    }
    const auto c = fitCircle(p);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->centre.x, 3, 1e-9);
    EXPECT_NEAR(c->centre.y, -4, 1e-9);
    EXPECT_NEAR(c->radius, 20, 1e-9);
    EXPECT_NEAR(c->rmsResidual, 0, 1e-9);
}

TEST(ACircleFit, NeedsThreePoints) {
    const std::vector<cv::Point2d> p{{0, 0}, {1, 1}};
    EXPECT_FALSE(fitCircle(p));
}

} // namespace
} // namespace rangefinder::ranging
