// SPDX-License-Identifier: Apache-2.0
// Tests of the capture thread: pairs measured and handed to the loop, a lost camera reported
// once and its return, idle stop, the heartbeat, the bounded queue.
#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include "app/daemon/camera_worker.h"
#include "app/ranging/area_cubic_model.h"
#include "app/vision/red_table.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::daemon {
namespace {

using namespace std::chrono_literals;

// A 30 fps camera looking at a red disc, its first frame `phase` late; it can be unplugged
// and plugged back. It keeps the time of every frame it hands out.
class FakeCamera final : public drivers::FrameSource {
public:
    explicit FakeCamera(std::string name, std::chrono::milliseconds phase = 0ms)
        : name_(std::move(name)), phase_(phase) {
        image_ = test::paper();
        test::drawDisc(image_, {320, 240}, 65, test::kRuby);
    }
    std::string name() const override { return name_; }
    tl::expected<void, drivers::FrameError> open() override {
        ++opens;
        streaming_ = true;
        return {};
    }
    void close() override {
        ++closes;
        streaming_ = false;
    }
    tl::expected<drivers::Frame, drivers::FrameError> next(std::chrono::milliseconds) override {
        std::this_thread::sleep_for(sequence_ == 0 ? 33ms + phase_ : 33ms);
        if (unplugged)
            return tl::unexpected(
                drivers::FrameError{drivers::FrameErrorKind::Lost, name_ + ": No such device"});
        drivers::Frame f;
        f.image = image_.clone();
        f.time = core::monotonicNow();
        f.sequence = sequence_++;
        if (f.sequence == 9)
            tenthAt = f.time;
        {
            std::lock_guard lock(timesMutex_);
            times_.push_back(f.time);
        }
        ++frames;
        return f;
    }
    // The longest interval between two of its frames so far (zero before the second).
    core::Time largestInterval() const {
        std::lock_guard lock(timesMutex_);
        core::Time largest{0};
        for (std::size_t i = 1; i < times_.size(); ++i)
            largest = std::max(largest, times_[i] - times_[i - 1]);
        return largest;
    }
    bool streaming() const override { return streaming_; }
    drivers::FrameStats stats() const override { return {}; }

    const cv::Mat& image() const { return image_; }
    std::atomic<bool> unplugged{false};
    std::atomic<int> opens{0}, closes{0};
    std::atomic<int> frames{0};        // frames handed out
    std::atomic<core::Time> tenthAt{}; // when the tenth was

private:
    std::string name_;
    std::chrono::milliseconds phase_;
    cv::Mat image_;
    std::atomic<bool> streaming_{false};
    std::uint32_t sequence_ = 0;
    mutable std::mutex timesMutex_;
    std::vector<core::Time> times_;
};

class ACameraWorker : public ::testing::Test {
protected:
    // Made once and held, as the daemon holds it, so the worker's first frame does not make
    // it (seconds under qemu-user on a busy machine, past these tests' waits).
    static void SetUpTestSuite() {
        table = vision::RedTable::shared(core::PixelFormat::Bgr, vision::VisionSettings{}.red);
    }
    static void TearDownTestSuite() { table.reset(); }
    static inline std::shared_ptr<const vision::RedTable> table;

    ranging::AreaCubicModel model;
    FakeCamera* left = nullptr;
    FakeCamera* right = nullptr;
    std::optional<CameraWorker> worker;

    void make(WorkerSettings settings = {}) {
        auto l = std::make_unique<FakeCamera>("left");
        // 22 ms (0.65 period) behind: its frames are nearest the left's next ones, and a pairer
        // whose tolerance were a whole period would take the left's previous.
        auto r = std::make_unique<FakeCamera>("right", 22ms);
        left = l.get();
        right = r.get();
        worker.emplace(std::make_unique<drivers::StereoSource>(std::move(l), std::move(r)), model,
                       settings);
        ASSERT_TRUE(worker->run());
    }
    // The events that arrive within `timeout`, waiting on the worker's descriptor as the loop
    // does, until `enough` says they suffice.
    std::vector<CameraEvent> events(
        std::chrono::milliseconds timeout,
        const std::function<bool(const std::vector<CameraEvent>&)>& enough = [](const auto&) {
            return false;
        }) {
        std::vector<CameraEvent> got;
        const core::Time end = core::monotonicNow() + timeout;
        while (core::monotonicNow() < end && !enough(got)) {
            pollfd p{worker->fd(), POLLIN, 0};
            if (poll(&p, 1, 20) <= 0)
                continue;
            for (CameraEvent& e : worker->drain())
                got.push_back(std::move(e));
        }
        return got;
    }
    static std::vector<appliance::Sample> samples(const std::vector<CameraEvent>& events) {
        std::vector<appliance::Sample> out;
        for (const CameraEvent& e : events)
            if (auto* s = std::get_if<appliance::Sample>(&e))
                out.push_back(*s);
        return out;
    }
    // What the pairer promises of a pair's skew: at most half the frame period it measured
    // (an average of either side's intervals, so never beyond the largest), or half the
    // nominal 30 fps period before it measured one. A loaded machine lengthens both.
    core::Time skewBound() const {
        const core::Time nominal = std::chrono::nanoseconds(1'000'000'000 / 30);
        return std::max({nominal, left->largestInterval(), right->largestInterval()}) / 2;
    }
    static auto atLeast(std::size_t n) {
        return [n](const std::vector<CameraEvent>& e) { return samples(e).size() >= n; };
    }
};

TEST_F(ACameraWorker, MeasuresEveryPairWithTheMeterAndHandsItToTheLoop) {
    make();
    worker->start();
    const auto got = samples(events(10s, atLeast(3)));
    ASSERT_GE(got.size(), 3u);
    ranging::PairMeter meter(model);
    const ranging::PairReading expected = meter.measure(left->image(), right->image());
    ASSERT_EQ(expected.status, ranging::Status::Ok);
    for (const appliance::Sample& s : got) {
        EXPECT_EQ(s.pair.status, ranging::Status::Ok);
        ASSERT_TRUE(s.pair.distanceCm);
        EXPECT_DOUBLE_EQ(*s.pair.distanceCm, *expected.distanceCm);
        EXPECT_GE(s.skew, core::Time{0});
        EXPECT_LE(s.skew, skewBound()) << "paired within half a period";
        EXPECT_LE(s.time, core::monotonicNow());
        EXPECT_FALSE(s.frames); // kept only when recording
    }
    EXPECT_LT(got[0].time, got[1].time);
}

TEST_F(ACameraWorker, KeepsBgrCopiesOfBothFramesWhenRecording) {
    WorkerSettings settings;
    settings.keepFrames = true;
    make(settings);
    worker->start();
    const auto got = samples(events(10s, atLeast(1)));
    ASSERT_FALSE(got.empty());
    ASSERT_TRUE(got[0].frames);
    EXPECT_EQ(got[0].frames->left.size(), cv::Size(640, 480));
    EXPECT_EQ(got[0].frames->right.type(), CV_8UC3);
}

TEST_F(ACameraWorker, ReportsALostCameraOnceAndItsReturn) {
    make();
    worker->start();
    ASSERT_FALSE(samples(events(10s, atLeast(1))).empty());
    right->unplugged = true;
    auto lost = events(1s); // many failed frames in that time
    int losses = 0;
    for (const CameraEvent& e : lost)
        if (auto* l = std::get_if<CameraLost>(&e)) {
            ++losses;
            EXPECT_EQ(l->side, core::Side::Right);
            EXPECT_THAT(l->why, ::testing::HasSubstr("right: No such device"));
        }
    EXPECT_EQ(losses, 1);
    right->unplugged = false;
    const auto back = events(10s, [](const std::vector<CameraEvent>& e) {
        return std::any_of(e.begin(), e.end(), [](const CameraEvent& x) {
            return std::holds_alternative<CameraBack>(x);
        });
    });
    const auto it = std::find_if(back.begin(), back.end(), [](const CameraEvent& x) {
        return std::holds_alternative<CameraBack>(x);
    });
    ASSERT_NE(it, back.end());
    EXPECT_EQ(std::get<CameraBack>(*it).side, core::Side::Right);
}

TEST_F(ACameraWorker, ClosesTheCamerasWhenStoppedAndOpensThemAgain) {
    make();
    worker->start();
    ASSERT_FALSE(samples(events(10s, atLeast(1))).empty());
    worker->stop();
    events(1s, [&](const auto&) { return left->closes > 0 && right->closes > 0; });
    EXPECT_GT(left->closes, 0);
    EXPECT_GT(right->closes, 0);
    (void)events(100ms); // what was in flight
    EXPECT_TRUE(samples(events(300ms)).empty()) << "no pairs while stopped";
    worker->start();
    EXPECT_FALSE(samples(events(10s, atLeast(1))).empty());
    EXPECT_EQ(left->opens, 2);
}

TEST_F(ACameraWorker, BeatsItsHeartWhileIdle) {
    make();
    const core::Time first = worker->heartbeat();
    std::this_thread::sleep_for(1200ms); // the idle loop wakes every 500 ms
    EXPECT_GT(worker->heartbeat(), first);
    EXPECT_EQ(left->opens, 0); // nothing streams before start()
}

// Waits on events, not the clock, so it runs under qemu-user too (the arm64 build's tests,
// RANGEFINDER_EMULATED), where the worker measures about a pair a second while the cameras
// make 30 frames: the frames handed out, then the pairs posted, read off the eventfd the
// loop would wait on (its counter adds up the posts; drain() still takes the events).
TEST_F(ACameraWorker, KeepsOnlyTheNewestEventsForALoopThatStoppedReading) {
    WorkerSettings settings;
    settings.maxWaiting = 3;
    make(settings);
    worker->start();
    std::uint64_t posted = 0;
    const auto countPosts = [&] {
        std::uint64_t n = 0;
        if (::read(worker->fd(), &n, sizeof n) == sizeof n)
            posted += n;
    };
    const core::Time end = core::monotonicNow() + 120s;
    // 16 frames a side: the pairer, four frames a side, then holds none before the 12th.
    while ((left->frames < 16 || right->frames < 16) && core::monotonicNow() < end) {
        std::this_thread::sleep_for(10ms);
        countPosts();
    }
    ASSERT_GE(left->frames, 16);
    countPosts();
    // Four more posts: the last three are of pairs taken after that, so after the tenth frame.
    const std::uint64_t mark = posted;
    while (posted < mark + 4 && core::monotonicNow() < end) {
        pollfd p{worker->fd(), POLLIN, 0};
        if (poll(&p, 1, 100) > 0)
            countPosts();
    }
    ASSERT_GE(posted, mark + 4);
    const auto got = samples(worker->drain());
    EXPECT_GT(posted, settings.maxWaiting) << "some were dropped";
    ASSERT_EQ(got.size(), 3u);
    EXPECT_LT(got[0].time, got[2].time);
    EXPECT_GT(got[0].time, left->tenthAt.load()); // the newest, not the first three
}

} // namespace
} // namespace rangefinder::daemon
