// SPDX-License-Identifier: Apache-2.0
// Tests of SyntheticPress: the edge pairs of keyboard and socket presses.
#include <gtest/gtest.h>

#include "drivers/gpio/synthetic_press.h"

namespace rangefinder::drivers {
namespace {

using core::Edge;
using core::monotonicNow;

using namespace std::chrono_literals;

TEST(ASyntheticPress, EndsNowAndStartsOneTapEarlier) {
    SyntheticPress press;
    const auto [down, up] = press.next(PressKind::Short, 10s);
    EXPECT_EQ(down.edge, Edge::Pressed);
    EXPECT_EQ(up.edge, Edge::Released);
    EXPECT_EQ(up.time, 10s);
    EXPECT_EQ(up.time - down.time, kShortPressDuration);
}

TEST(ASyntheticPress, HoldsALongPressForAtLeastASecond) {
    SyntheticPress press;
    const auto [down, up] = press.next(PressKind::Long, 10s);
    EXPECT_GE(up.time - down.time, 1s);
    EXPECT_EQ(up.time, 10s);
}

TEST(ASyntheticPress, NeverOverlapsTheLastPressAndKeepsItsLength) {
    SyntheticPress press;
    const auto first = press.next(PressKind::Long, 10s);
    const auto second = press.next(PressKind::Long, 10s + 200ms);
    EXPECT_GT(second[0].time, first[1].time);
    EXPECT_EQ(second[1].time - second[0].time, kLongPressDuration);
}

TEST(TheMonotonicClock, MovesForwardLikeTheKernelsEventClock) {
    const auto a = monotonicNow();
    const auto b = monotonicNow();
    EXPECT_GE(b, a);
    EXPECT_GT(a, 0ns);
}

} // namespace
} // namespace rangefinder::drivers
