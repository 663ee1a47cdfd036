// SPDX-License-Identifier: Apache-2.0
// Tests of the measurement statistics (robot paper eq. 2-4) and the thesis' eq. 3.3.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/statistics.h"

namespace rangefinder::ranging {
namespace {

TEST(ASummary, HasTheSampleStandardDeviationAndStandardError) {
    const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
    const Summary s = summarize(v);
    EXPECT_EQ(s.n, 8u);
    EXPECT_DOUBLE_EQ(s.mean, 5);
    EXPECT_NEAR(s.stddev, std::sqrt(32.0 / 7), 1e-12); // n - 1 in the denominator
    EXPECT_NEAR(s.standardError, std::sqrt(32.0 / 7) / std::sqrt(8.0), 1e-12);
    EXPECT_NEAR(s.threeSigma, 3 * s.standardError, 1e-12);
}

TEST(ASummary, OfOneValueHasNoSpread) {
    const std::vector<double> v{32.5};
    const Summary s = summarize(v);
    EXPECT_EQ(s.n, 1u);
    EXPECT_EQ(s.mean, 32.5);
    EXPECT_EQ(s.stddev, 0);
}

TEST(ASummary, OfNothingIsEmpty) {
    const Summary s = summarize(std::vector<double>{});
    EXPECT_EQ(s.n, 0u);
    EXPECT_EQ(s.mean, 0);
}

TEST(ASummary, StaysAccurateFarFromZero) {
    const std::vector<double> v{1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16};
    EXPECT_NEAR(summarize(v).stddev, std::sqrt(30.0), 1e-6);
}

TEST(TheErrorPercentage, IsSignedAndRelativeToTheActualDistance) {
    EXPECT_NEAR(errorPercent(24.9, 25), -0.4, 1e-12);
    EXPECT_NEAR(errorPercent(21.91, 25), -12.36, 1e-12);
    EXPECT_NEAR(errorPercent(55, 50), 10, 1e-12);
}

} // namespace
} // namespace rangefinder::ranging
