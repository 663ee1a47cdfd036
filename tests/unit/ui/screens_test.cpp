// SPDX-License-Identifier: Apache-2.0
// Tests of the screens: what a person reads on a 16x2 and a 20x4 display.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ui/glyphs.h"
#include "ui/screens.h"

namespace rangefinder::ui {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr Layout k16x2{16, 2};
constexpr Layout k20x4{20, 4};

void expectFits(const Lines& lines, Layout layout) {
    ASSERT_EQ(int(lines.size()), layout.rows);
    for (const auto& l : lines)
        EXPECT_EQ(int(l.size()), layout.columns) << "[" << l << "]";
}

ResultView reading(double cm, double pm = 0.2, int n = 10) {
    ResultView v;
    v.distanceCm = cm;
    v.plusMinusCm = pm;
    v.pairs = n;
    v.id = 42;
    return v;
}

TEST(TheResultScreen, ShowsTheDistanceItsSpreadAndTheCount) {
    const Lines l = result(k16x2, Units::Centimetres, reading(37.43));
    expectFits(l, k16x2);
    EXPECT_EQ(l[0], std::string("37.4 cm") + std::string(8, ' ') + kSaved);
    EXPECT_EQ(l[1], std::string(1, kPlusMinus) + "0.20" + std::string(7, ' ') + "n=10");
}

TEST(TheUnsentMark, StandsBeforeTheTickOfAResult) {
    const Lines l = withUnsentMark(result(k16x2, Units::Centimetres, reading(37.43)));
    expectFits(l, k16x2);
    EXPECT_EQ(l[0], std::string("37.4 cm") + std::string(7, ' ') + kUnsent + kSaved);
    EXPECT_EQ(l[1], result(k16x2, Units::Centimetres, reading(37.43))[1]);
}

TEST(TheUnsentMark, StandsBeforeTheCamerasWhenReadyAndAtTheEndOfAMessage) {
    const Lines r = withUnsentMark(ready(k16x2, false));
    EXPECT_EQ(r[0], std::string("Ready") + std::string(8, ' ') + kUnsent + kCamera + kCamera);
    const Lines m = withUnsentMark(message(k16x2, Message::NoTarget));
    EXPECT_EQ(m[0].back(), kUnsent);
    EXPECT_EQ(m[0].substr(0, 13), message(k16x2, Message::NoTarget)[0].substr(0, 13));
}

TEST(TheUnsentMark, NeverTouchesTextAndIsLeftOutWhereThereIsNoRoom) {
    const Lines full{"0123456789 12345", "x"};
    EXPECT_EQ(withUnsentMark(full), full);
}

TEST(TheResultScreen, MarksAReadingThatWasNotSaved) {
    ResultView v = reading(37.4);
    v.saved = ResultView::Saved::No;
    EXPECT_EQ(result(k16x2, Units::Centimetres, v)[0].back(), kUnsaved);
}

TEST(TheResultScreen, CanSayTheDiskIsFullInsteadOfTheCount) {
    ResultView v = reading(37.4);
    v.saved = ResultView::Saved::No;
    v.note = "disk full";
    EXPECT_EQ(result(k16x2, Units::Centimetres, v)[1],
              std::string(1, kPlusMinus) + "0.20" + std::string(2, ' ') + "disk full");
}

TEST(TheAsleepScreen, SaysHowToWake) {
    EXPECT_THAT(asleep(k16x2)[1], StartsWith("Press to wake"));
}

TEST(TheResultScreen, ShowsInchesWhenAsked) {
    const Lines l = result(k16x2, Units::Inches, reading(25.4, 2.54));
    EXPECT_THAT(l[0], StartsWith("10.0 in"));
    EXPECT_THAT(l[1], StartsWith(std::string(1, kPlusMinus) + "1.0"));
}

TEST(TheResultScreen, SaysBelowOrAboveTheCalibratedRange) {
    ResultView near = reading(21.9);
    near.range = ResultView::Range::TooNear;
    ResultView far = reading(61);
    far.range = ResultView::Range::TooFar;
    EXPECT_THAT(result(k16x2, Units::Centimetres, near)[0], StartsWith("<25 cm"));
    EXPECT_THAT(result(k16x2, Units::Centimetres, near)[1], StartsWith("too near"));
    EXPECT_THAT(result(k16x2, Units::Centimetres, far)[0], StartsWith(">50 cm"));
}

TEST(TheResultScreen, MarksContinuousMode) {
    ResultView v = reading(40);
    v.continuous = true;
    v.saved = ResultView::Saved::No;
    const Lines l = result(k16x2, Units::Centimetres, v);
    EXPECT_EQ(l[0].back(), kContinuous);
}

TEST(TheResultScreen, OnFourRowsAddsTheAreasAndTheHistoryRow) {
    ResultView v = reading(37.4);
    v.leftArea = 13466;
    v.rightArea = 13502;
    const Lines l = result(k20x4, Units::Centimetres, v);
    expectFits(l, k20x4);
    EXPECT_THAT(l[1], HasSubstr("s/rt n"));
    EXPECT_THAT(l[2], StartsWith("L 13466  R 13502 px"));
    EXPECT_THAT(l[3], StartsWith("saved #42"));
}

TEST(EveryMessage, FitsBothLayouts) {
    for (const Message m :
         {Message::NoTarget, Message::TargetCutOff, Message::NotRound, Message::LeftCameraLost,
          Message::RightCameraLost, Message::CamerasLost, Message::Waking, Message::PoweringOff,
          Message::DiskFull, Message::NoFrames}) {
        expectFits(message(k16x2, m), k16x2);
        expectFits(message(k20x4, m), k20x4);
        EXPECT_NE(message(k16x2, m)[0], std::string(16, ' '));
    }
}

TEST(TheMessages, SayWhatIsWrong) {
    EXPECT_THAT(message(k16x2, Message::NoTarget)[0], StartsWith("No red target"));
    EXPECT_THAT(message(k16x2, Message::TargetCutOff)[0], StartsWith("Target cut off"));
    EXPECT_THAT(message(k16x2, Message::NotRound)[0], StartsWith("Not round"));
    EXPECT_EQ(message(k16x2, Message::LeftCameraLost)[0], "Left camera lost");
    EXPECT_THAT(message(k20x4, Message::RightCameraLost)[0], StartsWith("Right camera lost"));
    EXPECT_THAT(message(k16x2, Message::RightCameraLost)[0], StartsWith("Right cam lost"));
}

TEST(TheTooTiltedScreen, ShowsTheTiltAndWhatToDo) {
    const Lines l = tooTilted(k16x2, 63.4);
    expectFits(l, k16x2);
    EXPECT_EQ(l[0], "Tilted 63 deg   ");
    EXPECT_EQ(l[1], "Face the disc   ");
    expectFits(tooTilted(k20x4, 79.9), k20x4);
}

TEST(TheDisagreeScreen, ShowsEachCamerasDistanceOrWhatToDo) {
    const Lines both = disagree(k16x2, Units::Centimetres, 28.14, 36.44);
    expectFits(both, k16x2);
    EXPECT_EQ(both[0], "Cameras disagree");
    EXPECT_EQ(both[1], "L28.1  R36.4 cm ");
    EXPECT_EQ(disagree(k16x2, Units::Inches, 28.14, 36.44)[1], "L11.1  R14.3 in ");
    const Lines methods = disagree(k20x4, Units::Centimetres, std::nullopt, std::nullopt);
    expectFits(methods, k20x4);
    EXPECT_EQ(methods[1], "Recalibrate rig     ");
}

TEST(TheSplash, ShowsTheVersion) {
    const Lines l = splash(k16x2, "0.1.0");
    EXPECT_THAT(l[0], StartsWith("rangefinder"));
    EXPECT_THAT(l[1], StartsWith("v0.1.0"));
}

TEST(TheProgressBar, FillsWithThePairsTaken) {
    EXPECT_EQ(measuring(k16x2, 0, 10)[1], std::string(16, '.'));
    EXPECT_EQ(measuring(k16x2, 5, 10)[1], std::string(8, '#') + std::string(8, '.'));
    EXPECT_EQ(measuring(k16x2, 10, 10)[1], std::string(16, '#'));
    EXPECT_EQ(measuring(k16x2, 12, 10)[1], std::string(16, '#'));
}

TEST(ALine, IsPaddedOrCutToTheWidth) {
    EXPECT_EQ(fit("abc", 5), "abc  ");
    EXPECT_EQ(fit("abcdefg", 5), "abcde");
}

} // namespace
} // namespace rangefinder::ui
