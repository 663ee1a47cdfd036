// SPDX-License-Identifier: Apache-2.0
// ReplayCamera on a tiny dataset written by the test: order, looping, timing, errors.
#include <filesystem>
#include <fstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "drivers/camera/replay_camera.h"
#include "fake_v4l2.h"
#include "tests/unit/support/image_bytes.h"

namespace rangefinder::drivers {
namespace {

using core::PixelFormat;
using core::Side;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

// Three pairs; left frame i is filled with grey 10*(i+1), right with 100+10*(i+1).
class AReplayCamera : public ::testing::Test {
protected:
    fs::path dir = testing::testFolder();

    void SetUp() override {
        fs::create_directories(dir / "img");
        std::ofstream manifest(dir / "manifest.csv");
        manifest << "left,right,actual_cm\n";
        for (int i = 0; i < 3; ++i) {
            const std::string l = "img/l" + std::to_string(i) + ".png";
            const std::string r = "img/r" + std::to_string(i) + ".png";
            cv::imwrite((dir / l).string(),
                        cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(10 * (i + 1))));
            cv::imwrite((dir / r).string(),
                        cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(100 + 10 * (i + 1))));
            manifest << l << "," << r << ",30\n";
        }
    }
    void TearDown() override { fs::remove_all(dir); }

    ReplaySettings settings(Side side = Side::Left, bool paced = false) {
        ReplaySettings s;
        s.dataset = dir;
        s.side = side;
        s.fps = 25;
        s.paced = paced;
        return s;
    }
    static int grey(const Frame& f) { return f.image.at<cv::Vec3b>(0, 0)[0]; }
};

TEST_F(AReplayCamera, PlaysTheLeftColumnInManifestOrderAndLoops) {
    ReplayCamera camera(settings());
    ASSERT_TRUE(camera.open());
    EXPECT_TRUE(camera.streaming());
    std::vector<int> greys;
    std::vector<std::uint32_t> sequences;
    for (int i = 0; i < 7; ++i) {
        auto f = camera.next(0ms);
        ASSERT_TRUE(f) << f.error().message;
        EXPECT_EQ(f->format, PixelFormat::Bgr);
        EXPECT_EQ(f->image.size(), cv::Size(64, 48));
        greys.push_back(grey(*f));
        sequences.push_back(f->sequence);
    }
    EXPECT_THAT(greys, ::testing::ElementsAre(10, 20, 30, 10, 20, 30, 10));
    EXPECT_THAT(sequences, ::testing::ElementsAre(0, 1, 2, 3, 4, 5, 6));
    EXPECT_EQ(camera.stats().frames, 7U);
}

TEST_F(AReplayCamera, PlaysTheRightColumnWhenAsked) {
    ReplayCamera camera(settings(Side::Right));
    ASSERT_TRUE(camera.open());
    auto f = camera.next(0ms);
    ASSERT_TRUE(f);
    EXPECT_EQ(grey(*f), 110);
    EXPECT_THAT(camera.name(), HasSubstr("(right)"));
}

TEST_F(AReplayCamera, StampsFramesOneFramePeriodApartOnTheMonotonicClock) {
    ReplayCamera camera(settings());
    const auto before = std::chrono::steady_clock::now().time_since_epoch();
    ASSERT_TRUE(camera.open());
    auto a = camera.next(0ms);
    auto b = camera.next(0ms);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(b->time - a->time, 40ms);
    EXPECT_GE(a->time, before);
    EXPECT_LT(a->time, before + 1s);
}

TEST_F(AReplayCamera, WaitsForEachFrameWhenPaced) {
    ReplayCamera camera(settings(Side::Left, true));
    ASSERT_TRUE(camera.open());
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 4; ++i)
        ASSERT_TRUE(camera.next(200ms));
    EXPECT_GE(std::chrono::steady_clock::now() - start, 3 * 40ms - 1ms);
    EXPECT_EQ(camera.stats().dropped, 0U);
}

TEST_F(AReplayCamera, TimesOutWhenTheNextFrameIsNotDueWithinTheTimeout) {
    ReplayCamera camera(settings(Side::Left, true));
    ASSERT_TRUE(camera.open());
    ASSERT_TRUE(camera.next(200ms)); // frame 0 is due at once
    auto r = camera.next(1ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Timeout);
}

TEST_F(AReplayCamera, DropsTheFramesAConsumerWasTooLateForLikeACamera) {
    ReplayCamera camera(settings(Side::Left, true));
    ASSERT_TRUE(camera.open());
    ASSERT_TRUE(camera.next(200ms));
    std::this_thread::sleep_for(130ms); // frames 1, 2 and 3 are due by now
    auto f = camera.next(200ms);
    ASSERT_TRUE(f);
    EXPECT_GE(f->sequence, 3U);
    EXPECT_EQ(camera.stats().dropped, f->sequence - 1);
}

TEST_F(AReplayCamera, HandsOutCopiesSoACallerCannotChangeTheNextLoop) {
    ReplayCamera camera(settings());
    ASSERT_TRUE(camera.open());
    auto first = camera.next(0ms);
    ASSERT_TRUE(first);
    first->image.setTo(cv::Scalar::all(255));
    camera.next(0ms);
    camera.next(0ms);
    auto again = camera.next(0ms);
    ASSERT_TRUE(again);
    EXPECT_EQ(grey(*again), 10);
}

TEST_F(AReplayCamera, RefusesABadImageNamingTheManifestLine) {
    std::ofstream(dir / "img" / "l1.png") << "not a png";
    ReplayCamera camera(settings());
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Failed);
    EXPECT_THAT(r.error().message, HasSubstr("manifest.csv:3: "));
    EXPECT_THAT(r.error().message, HasSubstr("l1.png: not a PNG or JPEG image"));
    EXPECT_FALSE(camera.streaming());
}

// Issue 14, defect 4: the daemon's replay loads frames with the same bounded loader, so a
// header claiming 30000x30000 is refused from the header (it used to cost minutes and GBs).
TEST_F(AReplayCamera, RefusesAFrameWhoseHeaderIsBeyondTheLimit) {
    const auto jpeg = test::withJpegSize(test::jpegOf(cv::Mat(48, 64, CV_8UC3)), 30000, 30000);
    std::ofstream(dir / "img" / "l1.png", std::ios::binary) << test::asString(jpeg);
    auto r = ReplayCamera(settings()).open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("manifest.csv:3: "));
    EXPECT_THAT(r.error().message, HasSubstr("l1.png: the header says 30000x30000, larger than"));
}

TEST_F(AReplayCamera, RefusesAMissingDatasetAndAnEmptyOne) {
    ReplaySettings s = settings();
    s.dataset = dir / "nope";
    EXPECT_THAT(ReplayCamera(s).open().error().message, HasSubstr("not a dataset folder"));
    std::ofstream(dir / "manifest.csv") << "left,right\n";
    EXPECT_THAT(ReplayCamera(settings()).open().error().message, HasSubstr("no frames to play"));
}

TEST_F(AReplayCamera, SaysItIsNotOpenBeforeOpenAndAfterClose) {
    ReplayCamera camera(settings());
    EXPECT_EQ(camera.next(0ms).error().kind, FrameErrorKind::Failed);
    ASSERT_TRUE(camera.open());
    camera.close();
    EXPECT_FALSE(camera.streaming());
    EXPECT_THAT(camera.next(0ms).error().message, HasSubstr("not open"));
}

} // namespace
} // namespace rangefinder::drivers
