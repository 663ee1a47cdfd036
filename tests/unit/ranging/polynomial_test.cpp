// SPDX-License-Identifier: Apache-2.0
// Tests of the real-root finder for cubics.
#include <cmath>

#include <gtest/gtest.h>

#include "app/ranging/polynomial.h"

namespace rangefinder::ranging {
namespace {

TEST(ACubicWithOneRealRoot, HasItFoundToFullPrecision) {
    const Cubic p{{120700, -6670.88, 134.5, -0.94447}};
    const auto roots = solve(p, 13466.3);
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_NEAR(p(roots[0]), 13466.3, 1e-8);
}

TEST(ACubicWithThreeRealRoots, HasAllThreeFoundInOrder) {
    // (x - 1)(x - 2)(x - 3) = x^3 - 6x^2 + 11x - 6
    const Cubic p{{-6, 11, -6, 1}};
    const auto roots = solve(p, 0);
    ASSERT_EQ(roots.size(), 3u);
    EXPECT_NEAR(roots[0], 1, 1e-12);
    EXPECT_NEAR(roots[1], 2, 1e-12);
    EXPECT_NEAR(roots[2], 3, 1e-12);
}

TEST(ACubicWithADoubleRoot, ReportsItOnce) {
    // (x - 2)^2 (x + 1) = x^3 - 3x^2 + 4
    const Cubic p{{4, 0, -3, 1}};
    const auto roots = solve(p, 0);
    ASSERT_EQ(roots.size(), 2u);
    EXPECT_NEAR(roots[0], -1, 1e-12);
    EXPECT_NEAR(roots[1], 2, 1e-7);
}

TEST(ALowerDegreePolynomial, IsSolvedToo) {
    EXPECT_EQ(solve(Cubic{{-4, 2, 0, 0}}, 0), std::vector<double>{2});
    const auto quad = solve(Cubic{{-4, 0, 1, 0}}, 0);
    ASSERT_EQ(quad.size(), 2u);
    EXPECT_NEAR(quad[0], -2, 1e-12);
    EXPECT_NEAR(quad[1], 2, 1e-12);
    EXPECT_TRUE(solve(Cubic{{1, 0, 4, 0}}, 0).empty()); // x^2 + 1/4 = 0 has no real root
    EXPECT_TRUE(solve(Cubic{{5, 0, 0, 0}}, 5).empty()); // a constant
}

TEST(ATargetFarOutsideTheFit, StillHasAFiniteRoot) {
    const Cubic p{{120700, -6670.88, 134.5, -0.94447}};
    for (const double y : {1.0, 50.0, 1e6, 1e12, -1e9}) {
        const auto roots = solve(p, y);
        ASSERT_EQ(roots.size(), 1u) << y;
        EXPECT_TRUE(std::isfinite(roots[0]));
        EXPECT_NEAR(p(roots[0]), y, 1e-9 * std::max(1.0, std::abs(y)));
    }
}

TEST(ANonFiniteValue, HasNoRoot) {
    const Cubic p{{-6, 11, -6, 1}};
    EXPECT_TRUE(solve(p, std::nan("")).empty());
    EXPECT_TRUE(solve(p, INFINITY).empty());
}

} // namespace
} // namespace rangefinder::ranging
