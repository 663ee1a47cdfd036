// SPDX-License-Identifier: Apache-2.0
// Tests of the Debouncer on scripted raw edges: bounces collapse, kernel timestamps survive.
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/gpio/debouncer.h"

namespace rangefinder::drivers {
namespace {

using core::ButtonEvent;
using core::Edge;

using namespace std::chrono_literals;
using testing::ElementsAre;
using testing::IsEmpty;

MATCHER_P2(IsEdge, edge, time, "") {
    return arg.edge == edge && arg.time == time;
}

struct Script {
    Debouncer debouncer{20ms};
    std::vector<ButtonEvent> out;

    Script() { debouncer.reset(false, 0ns); }
    Script& edge(bool active, std::chrono::nanoseconds at) {
        debouncer.edge({active, at}, out);
        return *this;
    }
    Script& settle(std::chrono::nanoseconds now) {
        debouncer.settle(now, out);
        return *this;
    }
};

TEST(ADebouncer, CollapsesContactBounceWithinTheWindowIntoOnePress) {
    Script s;
    s.edge(true, 100ms).edge(false, 101ms).edge(true, 103ms).edge(false, 105ms).edge(true, 106ms);
    s.settle(126ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms)));
    EXPECT_TRUE(s.debouncer.pressed());
}

TEST(ADebouncer, WaitsUntilTheLevelHeldForTheWholeWindow) {
    Script s;
    s.edge(true, 100ms).edge(false, 101ms).edge(true, 103ms);
    s.settle(122ms);
    EXPECT_THAT(s.out, IsEmpty());
    ASSERT_TRUE(s.debouncer.deadline());
    EXPECT_EQ(*s.debouncer.deadline(), 123ms);
    s.settle(123ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms)));
    EXPECT_FALSE(s.debouncer.deadline());
}

TEST(ADebouncer, ReportsTheReleaseWithTheTimeOfItsFirstEdge) {
    Script s;
    s.edge(true, 100ms).settle(130ms);
    s.edge(false, 400ms).edge(true, 402ms).edge(false, 404ms).settle(500ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms), IsEdge(Edge::Released, 400ms)));
}

TEST(ADebouncer, LetsALaterEdgeSettleTheLevelBeforeIt) {
    Script s;
    // No settle() between: the release 300 ms later proves the press was stable.
    s.edge(true, 100ms).edge(false, 400ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms)));
}

TEST(ADebouncer, DropsAGlitchShorterThanTheWindow) {
    Script s;
    s.edge(true, 100ms).edge(false, 105ms).settle(1s);
    EXPECT_THAT(s.out, IsEmpty());
    EXPECT_FALSE(s.debouncer.pressed());
    EXPECT_FALSE(s.debouncer.deadline());
}

TEST(ADebouncer, DatesAPressFromAGlitchJustBeforeIt) {
    Script s;
    // The glitch and the press are one burst: the level was never stable in between.
    s.edge(true, 100ms).edge(false, 102ms).edge(true, 110ms).settle(200ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms)));
}

TEST(ADebouncer, TreatsARepeatedLevelAsABounce) {
    Script s;
    s.edge(true, 100ms).settle(130ms);
    // The kernel read the level late twice: a release-press pair was missed.
    s.edge(true, 200ms).settle(215ms).edge(true, 216ms).settle(300ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms)));
}

TEST(ADebouncer, ClampsTimestampsThatGoBackwards) {
    Script s;
    s.edge(true, 100ms).edge(false, 90ms).edge(true, 95ms).settle(125ms);
    // The two late edges count at 100 ms, so the press holds from then.
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 100ms)));
}

TEST(ADebouncer, AcceptsEveryEdgeAtOnceWithAZeroWindow) {
    Script s;
    s.debouncer = Debouncer(0ns);
    s.debouncer.reset(false, 0ns);
    s.edge(true, 1ms).edge(false, 2ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Pressed, 1ms), IsEdge(Edge::Released, 2ms)));
}

TEST(ADebouncer, StartsFromTheLevelItIsResetTo) {
    Script s;
    s.debouncer.reset(true, 0ns);
    s.edge(false, 100ms).settle(200ms);
    EXPECT_THAT(s.out, ElementsAre(IsEdge(Edge::Released, 100ms)));
}

TEST(ADebouncer, AlwaysAlternatesEdgesInTimeOrderWhateverTheLineDoes) {
    std::mt19937 random(42);
    std::uniform_int_distribution<int> gapUs(50, 40'000);
    Script s;
    std::chrono::nanoseconds t = 0ns;
    bool level = false;
    for (int i = 0; i < 5000; ++i) {
        t += std::chrono::microseconds(gapUs(random));
        level = random() % 4 != 0 ? !level : level; // sometimes a repeated level
        s.edge(level, t);
        if (random() % 8 == 0)
            s.settle(t + std::chrono::microseconds(gapUs(random) / 2));
    }
    s.settle(t + 1s);
    ASSERT_GT(s.out.size(), 100u);
    for (std::size_t i = 0; i < s.out.size(); ++i) {
        EXPECT_EQ(s.out[i].edge, i % 2 == 0 ? Edge::Pressed : Edge::Released) << i;
        if (i > 0) {
            EXPECT_GT(s.out[i].time, s.out[i - 1].time) << i;
        }
    }
}

} // namespace
} // namespace rangefinder::drivers
