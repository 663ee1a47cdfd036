// SPDX-License-Identifier: Apache-2.0
// Tests of the press gestures: short, long and very long presses from edge times.
#include <gtest/gtest.h>

#include "ui/gestures.h"

namespace rangefinder::ui {
namespace {

using namespace std::chrono_literals;
using core::Time;

TEST(APress, ReleasedQuicklyIsShort) {
    GestureRecognizer g;
    EXPECT_FALSE(g.pressed(Time{10s}));
    EXPECT_EQ(g.released(Time{10s + 150ms}), Gesture::Short);
    EXPECT_FALSE(g.held());
}

TEST(APress, HeldForASecondIsLong) {
    GestureRecognizer g;
    g.pressed(Time{0s});
    EXPECT_FALSE(g.tick(Time{1500ms}));
    EXPECT_EQ(g.released(Time{1s}), Gesture::Long);
}

TEST(APress, HeldForFiveSecondsIsVeryLongWhileStillHeld) {
    GestureRecognizer g;
    g.pressed(Time{0s});
    EXPECT_EQ(g.deadline(), Time{5s});
    EXPECT_FALSE(g.tick(Time{4999ms}));
    EXPECT_EQ(g.tick(Time{5s}), Gesture::VeryLong);
    EXPECT_FALSE(g.tick(Time{6s})); // once
    EXPECT_FALSE(g.deadline());
    EXPECT_FALSE(g.released(Time{7s})); // the release after it means nothing
}

TEST(APress, ReleasedLateWithoutATickIsStillVeryLong) {
    GestureRecognizer g;
    g.pressed(Time{0s});
    EXPECT_EQ(g.released(Time{6s}), Gesture::VeryLong);
}

TEST(AReleaseWithoutAPress, IsIgnored) {
    GestureRecognizer g;
    EXPECT_FALSE(g.released(Time{1s}));
}

TEST(ASecondPressEdge, DoesNotRestartTheHold) {
    GestureRecognizer g;
    g.pressed(Time{0s});
    g.pressed(Time{900ms});
    EXPECT_EQ(g.released(Time{1100ms}), Gesture::Long);
}

TEST(TheThresholds, ComeFromTheSettings) {
    GestureRecognizer g({300ms, 2s});
    g.pressed(Time{0s});
    EXPECT_EQ(g.released(Time{400ms}), Gesture::Long);
    g.pressed(Time{1s});
    EXPECT_EQ(g.heldFor(Time{1500ms}), Time{500ms});
    EXPECT_EQ(g.tick(Time{3s}), Gesture::VeryLong);
}

} // namespace
} // namespace rangefinder::ui
