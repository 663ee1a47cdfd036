// SPDX-License-Identifier: Apache-2.0
// Tests of the thesis' cubic model against the thesis' own tables (4.3->4.4, 4.8->4.9, ...).
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/area_cubic_model.h"

namespace rangefinder::ranging {
namespace {

enum class Printed { Rounded, Truncated };

struct Vector {
    double area, distance; // the thesis' mean area and its printed theoretical distance
    Printed printed = Printed::Rounded;
};

// The thesis prints one decimal. Mostly it rounded: the root is within 0.05 of the printed
// value. Three entries of Table 4.4 (24.958 -> 24.9, 34.990 -> 34.9, 45.994 -> 45.9) were
// truncated instead: the root lies in [printed, printed + 0.1). Both are checked exactly,
// and the root itself must satisfy the cubic.
void expectTable(const std::vector<Vector>& table) {
    const AreaCubicModel model;
    for (const auto& [area, distance, printed] : table) {
        const auto x = model.distanceForArea(area);
        ASSERT_TRUE(x) << area;
        EXPECT_NEAR(model.cubic()(*x), area, 1e-7) << "area " << area;
        if (printed == Printed::Rounded) {
            EXPECT_NEAR(*x, distance, 0.05 + 1e-9) << "area " << area;
        } else {
            EXPECT_GE(*x, distance) << "area " << area;
            EXPECT_LT(*x, distance + 0.1) << "area " << area;
            EXPECT_GT(std::abs(*x - distance), 0.05) << "area " << area << " is not truncated";
        }
    }
}

TEST(TheThesisCubic, ReproducesTable4_4FromTable4_3) {
    expectTable({{23304.9, 24.9, Printed::Truncated},
                 {19048.9, 27.7},
                 {15780.6, 30.3},
                 {13454.5, 32.6},
                 {11494.5, 34.9, Printed::Truncated},
                 {9934.3, 37.4},
                 {8541.9, 40.2},
                 {7618.4, 42.5},
                 {6774.2, 45.1},
                 {6512.4, 45.9, Printed::Truncated},
                 {5952.9, 47.9}});
}

TEST(TheThesisCubic, ReproducesTable4_9FromTable4_8) {
    expectTable({{23177.3, 25.0},
                 {19541.4, 27.3},
                 {15935.5, 30.2},
                 {13466.3, 32.6},
                 {11477.5, 35.0},
                 {10016.9, 37.3},
                 {8661.9, 39.9},
                 {7579.1, 42.6},
                 {6776.5, 45.1},
                 {6028.3, 47.7},
                 {5393.0, 49.8}});
}

TEST(TheThesisCubic, ReproducesTable4_14FromTable4_13) {
    expectTable({{29167.1, 21.9},
                 {26437.1, 23.3},
                 {21934.4, 25.8},
                 {18776.6, 27.9},
                 {16357.9, 29.8},
                 {14245.5, 31.8},
                 {12568.6, 33.6},
                 {11118.7, 35.5},
                 {9921.2, 37.4},
                 {8925.6, 39.3},
                 {8020.7, 41.4}});
}

TEST(TheThesisCubic, ReproducesTables4_19And4_24) {
    expectTable({{10695.5, 36.2}, {8113.0, 41.2}, {9317.0, 38.5}});
    expectTable({{16529.0, 29.7}, {11697.0, 34.7}, {13650.5, 32.4}});
}

TEST(TheThesisCubic, GivesTheDoneWhenValues) {
    const AreaCubicModel model;
    EXPECT_NEAR(*model.distanceForArea(13466.3), 32.58, 0.01);
    EXPECT_NEAR(*model.distanceForArea(29167.1), 21.91, 0.01);
    EXPECT_TRUE(model.span().contains(32.58));
    EXPECT_FALSE(model.span().contains(21.91));
}

TEST(TheAreaModel, UsesTheVirtualCentreCameraTheMeanOfBothAreas) {
    const AreaCubicModel model;
    vision::Blob left, right;
    left.area = 13000;
    right.area = 13932.6;
    EXPECT_DOUBLE_EQ(*model.distanceCm(left, right), *model.distanceForArea(13466.3));
}

TEST(TheAreaModel, HasNoAnswerForANonPositiveOrNonFiniteArea) {
    const AreaCubicModel model;
    EXPECT_FALSE(model.distanceForArea(0));
    EXPECT_FALSE(model.distanceForArea(-5));
    EXPECT_FALSE(model.distanceForArea(std::nan("")));
    EXPECT_FALSE(model.distanceForArea(INFINITY));
}

TEST(AFittedCubicWithSeveralRoots, AnswersWithTheRootInsideItsSpan) {
    // area = (x - 10)(x - 30)(x - 60) + 1000 crosses 1000 at 10, 30 and 60.
    const Cubic c{{-18000 + 1000, 2700, -100, 1}};
    const AreaCubicModel model(c, DistanceRange{25, 50}, "fitted");
    EXPECT_NEAR(*model.distanceForArea(1000), 30, 1e-9);
    const AreaCubicModel nearTop(c, DistanceRange{52, 70}, "fitted");
    EXPECT_NEAR(*nearTop.distanceForArea(1000), 60, 1e-9);
}

} // namespace
} // namespace rangefinder::ranging
