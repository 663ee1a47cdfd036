// SPDX-License-Identifier: Apache-2.0
// FramePairer with scripted timestamps: tolerance, partners, drops and skew.
#include <gtest/gtest.h>

#include "drivers/camera/frame_pairer.h"

namespace rangefinder::drivers {
namespace {

using core::Side;

using namespace std::chrono_literals;

Frame at(std::chrono::microseconds t, std::uint32_t sequence = 0) {
    Frame f;
    f.time = t;
    f.sequence = sequence;
    return f;
}

TEST(AFramePairer, PairsFramesWithinHalfAFramePeriodAndReportsTheSkew) {
    FramePairer p;
    for (int i = 0; i < 3; ++i) {
        p.push(Side::Left, at(i * 33333us, i));
        p.push(Side::Right, at(i * 33333us + 5000us, 10 + i));
    }
    for (int i = 0; i < 3; ++i) {
        auto pair = p.pop();
        ASSERT_TRUE(pair);
        EXPECT_EQ(pair->left.sequence, static_cast<std::uint32_t>(i));
        EXPECT_EQ(pair->right.sequence, static_cast<std::uint32_t>(10 + i));
        EXPECT_EQ(pair->skew, -5ms);
    }
    EXPECT_FALSE(p.pop());
    EXPECT_EQ(p.unpaired(), 0U);
}

TEST(AFramePairer, WaitsForTheOtherSide) {
    FramePairer p;
    p.push(Side::Left, at(0us));
    EXPECT_FALSE(p.pop());
    EXPECT_EQ(p.queued(Side::Left), 1U);
    p.push(Side::Right, at(1000us));
    auto pair = p.pop();
    ASSERT_TRUE(pair);
    EXPECT_EQ(pair->skew, -1ms);
}

TEST(AFramePairer, DropsAFrameThatHasNoPartner) {
    FramePairer p;
    p.push(Side::Left, at(0us, 0)); // the right camera missed this one
    p.push(Side::Left, at(33333us, 1));
    p.push(Side::Right, at(33000us, 7));
    auto pair = p.pop();
    ASSERT_TRUE(pair);
    EXPECT_EQ(pair->left.sequence, 1U);
    EXPECT_EQ(pair->right.sequence, 7U);
    EXPECT_EQ(p.unpaired(), 1U);
}

TEST(AFramePairer, TakesTheCloserOfTwoCandidates) {
    PairerSettings s;
    s.maxSkew = 20ms;
    FramePairer p(s);
    p.push(Side::Left, at(0us, 0));
    p.push(Side::Left, at(20000us, 1));
    p.push(Side::Right, at(18000us, 5));
    auto pair = p.pop();
    ASSERT_TRUE(pair);
    EXPECT_EQ(pair->left.sequence, 1U);
    EXPECT_EQ(pair->skew, 2ms);
}

TEST(AFramePairer, KeepsToAConfiguredTolerance) {
    PairerSettings s;
    s.maxSkew = 2ms;
    FramePairer p(s);
    p.push(Side::Left, at(0us));
    p.push(Side::Right, at(3000us));
    EXPECT_FALSE(p.pop());
    EXPECT_EQ(p.unpaired(), 1U) << "the left frame can never be paired";
    EXPECT_EQ(p.queued(Side::Right), 1U);
}

TEST(AFramePairer, StartsWithHalfTheNominalPeriodAndThenMeasuresIt) {
    PairerSettings s;
    s.nominalFps = 30;
    FramePairer p(s);
    EXPECT_EQ(p.tolerance(), 16666666ns);
    for (int i = 0; i < 4; ++i) // the cameras really run at 10 fps
        p.push(Side::Left, at(i * 100000us));
    EXPECT_EQ(p.tolerance(), 50ms);
    p.push(Side::Right, at(0us));
    p.push(Side::Right, at(45000us)); // a faster side sets the tolerance
    EXPECT_EQ(p.tolerance(), 22500us);
}

TEST(AFramePairer, IgnoresTheGapOfAReopenWhenMeasuringThePeriod) {
    FramePairer p;
    p.push(Side::Left, at(0us));
    p.push(Side::Left, at(33333us));
    p.push(Side::Left, at(5'000'000us));
    EXPECT_NEAR(static_cast<double>(p.tolerance().count()), 16666500.0, 1000.0);
}

TEST(AFramePairer, KeepsAtMostDepthFramesPerSide) {
    PairerSettings s;
    s.depth = 2;
    FramePairer p(s);
    for (int i = 0; i < 5; ++i)
        p.push(Side::Left, at(i * 33333us, i));
    EXPECT_EQ(p.queued(Side::Left), 2U);
    EXPECT_EQ(p.unpaired(), 3U);
    p.push(Side::Right, at(4 * 33333us));
    auto pair = p.pop();
    ASSERT_TRUE(pair);
    EXPECT_EQ(pair->left.sequence, 4U);
}

TEST(AFramePairer, ForgetsEverythingOnClear) {
    FramePairer p;
    p.push(Side::Left, at(0us));
    p.push(Side::Right, at(100000us));
    p.clear();
    EXPECT_EQ(p.queued(Side::Left), 0U);
    EXPECT_EQ(p.queued(Side::Right), 0U);
    EXPECT_FALSE(p.pop());
}

} // namespace
} // namespace rangefinder::drivers
