// SPDX-License-Identifier: Apache-2.0
// Tests of the measuring state machine: presses, the ring, continuous mode, camera loss,
// sleep, saving and power-off, with fake ports and a fake clock.
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/appliance/appliance.h"
#include "app/ranging/area_cubic_model.h"
#include "tests/unit/support/detections.h"
#include "ui/glyphs.h"

namespace rangefinder::appliance {
namespace {

using test::seen;

using namespace std::chrono_literals;
using core::Side;
using core::Time;
using ::testing::HasSubstr;
using ::testing::StartsWith;

struct FakeCameras : Cameras {
    int starts = 0, stops = 0;
    void start() override { ++starts; }
    void stop() override { ++stops; }
};

struct FakeScreen : Screen {
    std::vector<ui::Lines> shown;
    void show(const ui::Lines& lines) override { shown.push_back(lines); }
};

struct FakeStore : Store {
    std::vector<Completed> saved;
    std::optional<SaveFailure> failing;
    tl::expected<std::int64_t, SaveError> save(const Completed& r) override {
        if (failing)
            return tl::unexpected(SaveError{*failing, "no space left on device"});
        saved.push_back(r);
        return std::int64_t(saved.size());
    }
};

struct FakePower : Power {
    int offs = 0;
    void powerOff() override { ++offs; }
};

struct FakeObserver : Observer {
    std::vector<std::string> statuses;
    int readings = 0;
    void reading(const Completed&, const tl::expected<std::int64_t, SaveError>&) override {
        ++readings;
    }
    void status(const std::string& text) override { statuses.push_back(text); }
};

class AnAppliance : public ::testing::Test {
protected:
    Time clock{100s};
    FakeCameras cameras;
    FakeScreen screen;
    FakeStore store;
    FakePower power;
    FakeObserver observer;
    ranging::AreaCubicModel model;
    ApplianceSettings settings;
    std::optional<Appliance> app;

    void make() {
        app.emplace(
            settings, model,
            Ports{[this] { return clock; }, cameras, screen, store, nullptr, power, observer});
        app->start();
    }
    void SetUp() override {
        settings.idleTimeout = 60s;
        make();
    }
    void advance(Time dt) {
        clock += dt;
        app->tick();
    }
    // A pair every 33 ms for `count` frames, each seeing a disc of `area` pixels.
    void stream(int count, double area = 13466.3) {
        for (int i = 0; i < count; ++i) {
            clock += 33ms;
            ranging::PairReading p = ranging::measurePair(seen(area), seen(area), model);
            app->onSample(Sample{p, clock, 1ms, nullptr});
        }
        app->tick();
    }
    // Pairs whose right camera sees the disc `ratio` times the left's area.
    void streamDisagreeing(int count, double leftArea, double ratio) {
        for (int i = 0; i < count; ++i) {
            clock += 33ms;
            ranging::PairReading p =
                ranging::measurePair(seen(leftArea), seen(leftArea * ratio), model);
            app->onSample(Sample{p, clock, 1ms, nullptr});
        }
        app->tick();
    }
    void streamFailing(int count, vision::TargetStatus status) {
        for (int i = 0; i < count; ++i) {
            clock += 33ms;
            vision::Detection d;
            d.status = status;
            app->onSample(Sample{ranging::measurePair(d, seen(1), model), clock, 1ms, nullptr});
        }
    }
    void press(Time hold = 120ms) {
        app->onEdge({core::Edge::Pressed, clock});
        clock += hold;
        app->tick();
        app->onEdge({core::Edge::Released, clock});
    }
    const ui::Lines& lcd() const { return app->screen(); }
};

TEST_F(AnAppliance, ShowsTheSplashThenReadyWhenPairsFlow) {
    EXPECT_THAT(screen.shown.front()[0], StartsWith("rangefinder"));
    EXPECT_EQ(cameras.starts, 1);
    EXPECT_EQ(app->state(), State::Starting);
    stream(30);
    EXPECT_EQ(app->state(), State::Ready);
    EXPECT_THAT(lcd()[0], StartsWith("Ready"));
}

TEST_F(AnAppliance, PressShowsTheResultAtOnceFromThePairsSeenWhileAiming) {
    stream(30);
    const std::size_t before = screen.shown.size();
    press();
    EXPECT_EQ(app->state(), State::Showing);
    ASSERT_EQ(store.saved.size(), 1u);
    EXPECT_EQ(store.saved[0].samples.size(), 10u);
    // The pairs were taken before the press: no waiting, one screen update.
    EXPECT_EQ(screen.shown.size(), before + 1);
    EXPECT_THAT(lcd()[0], StartsWith("32.6 cm"));
    EXPECT_EQ(lcd()[0].back(), ui::kSaved);
    EXPECT_THAT(lcd()[1], HasSubstr("n=10"));
    EXPECT_EQ(observer.readings, 1);
}

TEST_F(AnAppliance, PressRightAfterStartWaitsForTheMissingPairs) {
    stream(4);
    press();
    EXPECT_EQ(app->state(), State::Measuring);
    EXPECT_THAT(lcd()[0], StartsWith("Measuring"));
    stream(5);
    EXPECT_EQ(app->state(), State::Measuring);
    stream(1);
    EXPECT_EQ(app->state(), State::Showing);
    EXPECT_EQ(store.saved.at(0).samples.size(), 10u);
}

TEST_F(AnAppliance, PressAfterCapturePolicyIgnoresTheRing) {
    settings.capture = Capture::AfterPress;
    make();
    stream(30);
    const Time pressed = clock;
    press(10ms);
    EXPECT_EQ(app->state(), State::Measuring);
    stream(10);
    ASSERT_EQ(store.saved.size(), 1u);
    for (const Sample& s : store.saved[0].samples)
        EXPECT_GT(s.time, pressed);
}

TEST_F(AnAppliance, StalePairsInTheRingAreNotUsed) {
    stream(30);
    clock += 5s; // the pairs above are old now
    press();
    EXPECT_EQ(app->state(), State::Measuring);
}

TEST_F(AnAppliance, MeasuringGivesUpAfterTheTimeoutWithWhatItHas) {
    stream(30);
    clock += 5s;
    press(10ms);
    stream(3);
    advance(settings.measureTimeout);
    EXPECT_EQ(app->state(), State::Showing);
    ASSERT_EQ(store.saved.size(), 1u);
    EXPECT_EQ(store.saved[0].samples.size(), 3u);
}

TEST_F(AnAppliance, MeasuringWithNoPairsAtAllSaysSo) {
    stream(30);
    clock += 5s;
    press(10ms);
    advance(settings.measureTimeout);
    EXPECT_THAT(lcd()[0], StartsWith("No frames"));
}

TEST_F(AnAppliance, NoTargetIsShownAsAMessageAndStillStored) {
    stream(2);
    streamFailing(20, vision::TargetStatus::NoTarget);
    press();
    EXPECT_THAT(lcd()[0], StartsWith("No red target"));
    ASSERT_EQ(store.saved.size(), 1u);
    EXPECT_EQ(store.saved[0].reading.status, ranging::Status::NoTarget);
}

TEST_F(AnAppliance, CamerasThatDisagreeAreShownWithEachCamerasDistanceAndStored) {
    streamDisagreeing(30, 11600, 1.21); // issue 14's damaged frame: areas 21 % apart
    press();
    EXPECT_EQ(lcd()[0], "Cameras disagree");
    EXPECT_EQ(lcd()[1], "L34.8  R32.0 cm "); // each camera's own distance
    ASSERT_EQ(store.saved.size(), 1u);
    EXPECT_EQ(store.saved[0].reading.status, ranging::Status::Inconsistent);
    EXPECT_FALSE(store.saved[0].reading.distanceCm);
}

TEST_F(AnAppliance, ACutOffTargetIsShownAsSuch) {
    stream(2);
    streamFailing(20, vision::TargetStatus::CutOff);
    press();
    EXPECT_THAT(lcd()[0], StartsWith("Target cut off"));
}

TEST_F(AnAppliance, AReadingOutsideTheSpanShowsBelowOrAbove) {
    stream(30, 29167.1);
    press();
    EXPECT_THAT(lcd()[0], StartsWith("<25 cm"));
    stream(30, 3000);
    press();
    EXPECT_THAT(lcd()[0], StartsWith(">50 cm"));
}

TEST_F(AnAppliance, LongPressTogglesContinuousMode) {
    stream(30);
    press(1200ms);
    EXPECT_TRUE(app->continuous());
    EXPECT_EQ(app->state(), State::Continuous);
    const std::size_t saved = store.saved.size();
    stream(60, 11477.5); // 2 s of live readings
    EXPECT_THAT(lcd()[0], StartsWith("35.0 cm"));
    EXPECT_EQ(lcd()[0].back(), ui::kContinuous);
    EXPECT_EQ(store.saved.size(), saved); // live readings are not stored one by one
    press(1200ms);
    EXPECT_FALSE(app->continuous());
}

TEST_F(AnAppliance, ContinuousModeRefreshesAtMostEveryRefreshInterval) {
    stream(30);
    press(1200ms);
    const std::size_t before = screen.shown.size();
    stream(30); // 1 s at 30 fps
    const std::size_t updates = screen.shown.size() - before;
    EXPECT_GE(updates, 3u);
    EXPECT_LE(updates, 5u); // every 250 ms, not every frame
}

TEST_F(AnAppliance, AShortPressInContinuousModeFreezesAndStoresTheReading) {
    stream(30);
    press(1200ms);
    const std::size_t saved = store.saved.size();
    stream(30, 11477.5);
    press();
    EXPECT_FALSE(app->continuous());
    EXPECT_EQ(app->state(), State::Showing);
    EXPECT_EQ(store.saved.size(), saved + 1);
    EXPECT_TRUE(store.saved.back().continuous());
    EXPECT_THAT(lcd()[0], StartsWith("35.0 cm"));
}

TEST_F(AnAppliance, ALostCameraIsShownAndTheApplianceRecovers) {
    stream(30);
    app->onCameraLost(Side::Left, "/dev/video0: No such device");
    EXPECT_EQ(app->state(), State::Lost);
    EXPECT_EQ(lcd()[0], "Left camera lost");
    press(); // nothing to measure with
    EXPECT_EQ(lcd()[0], "Left camera lost");
    EXPECT_TRUE(store.saved.empty());
    app->onCameraBack(Side::Left);
    EXPECT_EQ(app->state(), State::Ready);
    stream(30);
    press();
    EXPECT_THAT(lcd()[0], StartsWith("32.6 cm"));
}

TEST_F(AnAppliance, BothCamerasLostSayBoth) {
    app->onCameraLost(Side::Right, "gone");
    EXPECT_THAT(lcd()[0], StartsWith("Right cam lost"));
    app->onCameraLost(Side::Left, "gone");
    EXPECT_THAT(lcd()[0], StartsWith("Cameras lost"));
    stream(1); // pairs again: both are back
    EXPECT_EQ(app->state(), State::Ready);
}

TEST_F(AnAppliance, ALostCameraAbortsAMeasurement) {
    stream(3);
    press();
    ASSERT_EQ(app->state(), State::Measuring);
    app->onCameraLost(Side::Right, "gone");
    advance(settings.measureTimeout);
    EXPECT_EQ(app->state(), State::Lost);
    EXPECT_TRUE(store.saved.empty());
}

TEST_F(AnAppliance, SleepsAfterTheIdleTimeAndWakesOnAPress) {
    stream(30);
    advance(61s);
    EXPECT_EQ(app->state(), State::Asleep);
    EXPECT_EQ(cameras.stops, 1);
    EXPECT_THAT(lcd()[0], StartsWith("Asleep"));
    press();
    EXPECT_EQ(cameras.starts, 2);
    EXPECT_EQ(app->state(), State::Waking);
    EXPECT_THAT(lcd()[0], StartsWith("Waking cameras"));
    stream(10);
    EXPECT_EQ(app->state(), State::Showing);
    EXPECT_THAT(lcd()[0], StartsWith("32.6 cm"));
}

TEST_F(AnAppliance, DoesNotSleepInContinuousMode) {
    stream(30);
    press(1200ms);
    advance(120s);
    EXPECT_EQ(app->state(), State::Continuous);
}

TEST_F(AnAppliance, AVeryLongPressPowersOffWhileTheButtonIsHeld) {
    stream(30);
    app->onEdge({core::Edge::Pressed, clock});
    advance(4s);
    EXPECT_EQ(power.offs, 0);
    ASSERT_TRUE(app->nextDeadline());
    clock = *app->nextDeadline();
    app->tick();
    EXPECT_EQ(power.offs, 1);
    EXPECT_EQ(app->state(), State::PoweringOff);
    EXPECT_THAT(lcd()[0], StartsWith("Powering off"));
    app->onEdge({core::Edge::Released, clock});
    stream(5);
    EXPECT_EQ(app->state(), State::PoweringOff);
}

TEST_F(AnAppliance, AFullDiskIsShownAndMeasuringGoesOn) {
    stream(30);
    store.failing = SaveFailure::DiskFull;
    press();
    EXPECT_THAT(lcd()[0], StartsWith("32.6 cm"));
    EXPECT_EQ(lcd()[0].back(), ui::kUnsaved);
    EXPECT_THAT(lcd()[1], HasSubstr("disk full"));
    stream(30);
    store.failing.reset(); // space freed: measuring went on
    press();
    EXPECT_EQ(lcd()[0].back(), ui::kSaved);
    EXPECT_EQ(store.saved.size(), 1u);
}

TEST_F(AnAppliance, TellsTheServiceManagerWhatItIsDoing) {
    stream(30);
    press();
    EXPECT_THAT(observer.statuses, ::testing::Contains("Ready"));
    EXPECT_THAT(observer.statuses.back(), StartsWith("Showing ok"));
}

TEST_F(AnAppliance, TellsTheServiceManagerWhichCameraIsLostWithoutThePadding) {
    stream(30);
    app->onCameraLost(Side::Left, "/dev/video0: No such device");
    EXPECT_EQ(observer.statuses.back(), "Left camera lost");
    app->onCameraLost(Side::Right, "/dev/video2: No such device");
    EXPECT_EQ(observer.statuses.back(), "Cameras lost");
}

TEST_F(AnAppliance, ArmsItsTimerForTheNextDeadline) {
    ASSERT_TRUE(app->nextDeadline());
    EXPECT_EQ(*app->nextDeadline(), clock + settings.splashTime);
    stream(30);
    press();
    ASSERT_TRUE(app->nextDeadline());
    EXPECT_EQ(*app->nextDeadline(), clock + settings.idleTimeout); // idle since the release
}

} // namespace
} // namespace rangefinder::appliance
