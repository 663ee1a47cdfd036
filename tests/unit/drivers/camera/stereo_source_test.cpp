// SPDX-License-Identifier: Apache-2.0
// StereoSource over scripted sources (and two replayed datasets): pairs, losses, timeouts.
#include <algorithm>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "base/core/clock.h"
#include "drivers/camera/replay_camera.h"
#include "drivers/camera/stereo_source.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

using core::Side;

using ::testing::HasSubstr;
using namespace std::chrono_literals;

// A FrameSource that hands out what the test scripts, from its capture thread.
class ScriptedSource final : public FrameSource {
public:
    struct State {
        std::mutex mutex;
        std::deque<tl::expected<Frame, FrameError>> script;
        bool openFails = false;
        bool closed = false;
        int opens = 0;
    };
    explicit ScriptedSource(std::string name, std::shared_ptr<State> state)
        : name_(std::move(name)), state_(std::move(state)) {}

    std::string name() const override { return name_; }
    tl::expected<void, FrameError> open() override {
        std::lock_guard lock(state_->mutex);
        ++state_->opens;
        if (state_->openFails)
            return tl::unexpected(FrameError{FrameErrorKind::Lost, name_ + ": open: No such file"});
        return {};
    }
    void close() override {
        std::lock_guard lock(state_->mutex);
        state_->closed = true;
    }
    tl::expected<Frame, FrameError> next(std::chrono::milliseconds timeout) override {
        {
            std::lock_guard lock(state_->mutex);
            if (!state_->script.empty()) {
                auto r = std::move(state_->script.front());
                state_->script.pop_front();
                return r;
            }
        }
        std::this_thread::sleep_for(std::min<std::chrono::milliseconds>(timeout, 2ms));
        return tl::unexpected(FrameError{FrameErrorKind::Timeout, name_ + ": timeout"});
    }
    bool streaming() const override { return true; }
    FrameStats stats() const override { return {}; }

private:
    std::string name_;
    std::shared_ptr<State> state_;
};

Frame at(std::chrono::nanoseconds t, std::uint32_t sequence) {
    Frame f;
    f.image = cv::Mat(2, 2, CV_8UC3, cv::Scalar::all(sequence));
    f.time = t;
    f.sequence = sequence;
    return f;
}

tl::unexpected<FrameError> lost(const std::string& what) {
    return tl::unexpected(FrameError{FrameErrorKind::Lost, what});
}

class AStereoSource : public ::testing::Test {
protected:
    std::shared_ptr<ScriptedSource::State> left = std::make_shared<ScriptedSource::State>();
    std::shared_ptr<ScriptedSource::State> right = std::make_shared<ScriptedSource::State>();

    std::unique_ptr<StereoSource> make() {
        StereoSettings s;
        s.captureTimeout = 5ms;
        return std::make_unique<StereoSource>(std::make_unique<ScriptedSource>("L", left),
                                              std::make_unique<ScriptedSource>("R", right), s);
    }
    static void script(ScriptedSource::State& st, tl::expected<Frame, FrameError> r) {
        std::lock_guard lock(st.mutex);
        st.script.push_back(std::move(r));
    }
    // The current monotonic time, so frames pass discard()'s cut-off.
    static std::chrono::nanoseconds now() {
        return std::chrono::steady_clock::now().time_since_epoch();
    }
};

TEST_F(AStereoSource, PairsTheTwoCamerasFramesAndReportsTheSkew) {
    auto stereo = make();
    ASSERT_TRUE(stereo->start());
    const auto t = now();
    script(*left, at(t, 1));
    script(*right, at(t + 4ms, 2));
    auto pair = stereo->next(1s);
    ASSERT_TRUE(pair) << pair.error().message;
    EXPECT_EQ(pair->left.sequence, 1U);
    EXPECT_EQ(pair->right.sequence, 2U);
    EXPECT_EQ(pair->skew, -4ms);
    EXPECT_EQ(stereo->stats().pairs, 1U);
    EXPECT_EQ(stereo->stats().largestSkew, 4ms);
}

TEST_F(AStereoSource, SaysAtOnceWhichSideIsLostAndPairsAgainWhenItIsBack) {
    auto stereo = make();
    ASSERT_TRUE(stereo->start());
    script(*right, lost("R: VIDIOC_DQBUF: No such device"));
    const auto start = std::chrono::steady_clock::now();
    auto r = stereo->next(5s);
    ASSERT_FALSE(r);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 2s) << "reported at once, not at timeout";
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_EQ(r.error().side, Side::Right);
    EXPECT_EQ(r.error().message, "R: VIDIOC_DQBUF: No such device");
    EXPECT_TRUE(stereo->lost(Side::Right));
    EXPECT_FALSE(stereo->lost(Side::Left));

    // Still lost: the next call waits its timeout out, then says so again.
    const auto again = std::chrono::steady_clock::now();
    auto r2 = stereo->next(50ms);
    ASSERT_FALSE(r2);
    EXPECT_EQ(r2.error().kind, FrameErrorKind::Lost);
    EXPECT_GE(std::chrono::steady_clock::now() - again, 45ms);

    const auto t = now();
    script(*left, at(t, 5));
    script(*right, at(t + 1ms, 6));
    auto pair = stereo->next(1s);
    ASSERT_TRUE(pair) << pair.error().message;
    EXPECT_FALSE(stereo->lost(Side::Right));
}

TEST_F(AStereoSource, SaysBothWhenBothAreLost) {
    auto stereo = make();
    ASSERT_TRUE(stereo->start());
    script(*left, lost("L gone"));
    script(*right, lost("R gone"));
    // Each loss is reported once as it happens; once both are down, a call says both. A
    // timeout (no side either) only means the capture threads have not run yet: a busy machine.
    tl::expected<StereoFrame, StereoError> r;
    for (int i = 0; i < 1000; ++i) {
        r = stereo->next(10ms);
        if (!r && !r.error().side && r.error().kind != FrameErrorKind::Timeout)
            break;
    }
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_FALSE(r.error().side);
    EXPECT_THAT(r.error().message, HasSubstr("L gone"));
    EXPECT_THAT(r.error().message, HasSubstr("R gone"));
}

TEST_F(AStereoSource, TimesOutNamingTheSilentCamera) {
    auto stereo = make();
    ASSERT_TRUE(stereo->start());
    script(*left, at(now(), 1));
    auto r = stereo->next(50ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Timeout);
    EXPECT_EQ(r.error().side, Side::Right);
    EXPECT_EQ(r.error().message, "no frame from the right camera (R)");
}

TEST_F(AStereoSource, ReportsASideThatDidNotOpenAndRetriesIt) {
    right->openFails = true;
    auto stereo = make();
    auto started = stereo->start();
    ASSERT_FALSE(started);
    EXPECT_EQ(started.error().side, Side::Right);
    EXPECT_TRUE(stereo->running());
    EXPECT_TRUE(stereo->lost(Side::Right));
    auto first = stereo->next(1s);
    ASSERT_FALSE(first);
    EXPECT_EQ(first.error().kind, FrameErrorKind::Lost);
    EXPECT_EQ(first.error().side, Side::Right);
    EXPECT_EQ(first.error().message, "R: open: No such file");
    // The source's own next() reopens it (as V4l2Camera does); here it starts delivering.
    const auto t = now();
    script(*left, at(t, 1));
    script(*right, at(t, 2));
    auto pair = stereo->next(1s);
    ASSERT_TRUE(pair) << pair.error().message;
    EXPECT_FALSE(stereo->lost(Side::Right));
}

TEST_F(AStereoSource, DiscardsFramesTakenBeforeAPress) {
    auto stereo = make();
    ASSERT_TRUE(stereo->start());
    const auto old = now();
    script(*left, at(old, 1));
    script(*right, at(old, 2));
    std::this_thread::sleep_for(50ms); // captured and queued
    stereo->discard();
    const auto t = now();
    script(*left, at(old + 1ms, 3)); // in flight at the press: older than it
    script(*left, at(t + 1ms, 4));
    script(*right, at(t + 2ms, 5));
    auto pair = stereo->next(1s);
    ASSERT_TRUE(pair) << pair.error().message;
    EXPECT_EQ(pair->left.sequence, 4U);
    EXPECT_EQ(pair->right.sequence, 5U);
}

TEST_F(AStereoSource, ClosesBothSourcesWhenStopped) {
    auto stereo = make();
    ASSERT_TRUE(stereo->start());
    stereo->stop();
    EXPECT_FALSE(stereo->running());
    EXPECT_TRUE(left->closed);
    EXPECT_TRUE(right->closed);
    auto r = stereo->next(10ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Failed);
}

// A camera whose frames are taken `late` after the source's (each stamped and handed out that
// much later): two cameras out of phase. It keeps the times of the frames it handed out.
class Later final : public FrameSource {
public:
    Later(std::unique_ptr<FrameSource> source, std::chrono::milliseconds late)
        : source_(std::move(source)), late_(late) {}
    std::string name() const override { return source_->name(); }
    tl::expected<void, FrameError> open() override { return source_->open(); }
    void close() override { source_->close(); }
    tl::expected<Frame, FrameError> next(std::chrono::milliseconds timeout) override {
        auto frame = source_->next(timeout);
        if (frame) {
            frame->time += late_;
            if (const auto wait = frame->time - core::monotonicNow(); wait > 0ns)
                std::this_thread::sleep_for(wait);
            std::lock_guard lock(mutex_);
            times_.push_back(frame->time);
        }
        return frame;
    }
    bool streaming() const override { return source_->streaming(); }
    FrameStats stats() const override { return source_->stats(); }
    // The longest interval between two frames it handed out (zero before the second).
    std::chrono::nanoseconds largestInterval() const {
        std::lock_guard lock(mutex_);
        std::chrono::nanoseconds largest{0};
        for (std::size_t i = 1; i < times_.size(); ++i)
            largest = std::max(largest, times_[i] - times_[i - 1]);
        return largest;
    }

private:
    std::unique_ptr<FrameSource> source_;
    std::chrono::milliseconds late_;
    mutable std::mutex mutex_;
    std::vector<std::chrono::nanoseconds> times_;
};

TEST(AStereoSourceOfTwoReplayedDatasets, PairsFramesWithinHalfAFramePeriod) {
    namespace fs = std::filesystem;
    const fs::path dir = testing::testFolder();
    cv::imwrite((dir / "l.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(0, 0, 255)));
    cv::imwrite((dir / "r.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(255, 0, 0)));
    std::ofstream(dir / "manifest.csv") << "left,right\nl.png,r.png\n";
    ReplaySettings l, r;
    l.dataset = r.dataset = dir;
    r.side = Side::Right;
    l.fps = r.fps = 20;
    StereoSettings settings;
    settings.pairing.nominalFps = l.fps; // as the daemon sets it (app/devices)
    // The right camera 35 ms (0.7 period) behind: its frame is nearest the left's next one,
    // and a pairer whose tolerance were a whole period would take the left's previous.
    auto left = std::make_unique<Later>(std::make_unique<ReplayCamera>(l), 0ms);
    auto right = std::make_unique<Later>(std::make_unique<ReplayCamera>(r), 35ms);
    const Later& lc = *left;
    const Later& rc = *right;
    StereoSource stereo(std::move(left), std::move(right), settings);
    ASSERT_TRUE(stereo.start());
    std::vector<std::chrono::nanoseconds> skews;
    for (int i = 0; i < 5; ++i) {
        auto pair = stereo.next(1s);
        ASSERT_TRUE(pair) << pair.error().message;
        skews.push_back(pair->skew < 0ns ? -pair->skew : pair->skew);
        EXPECT_EQ(pair->left.image.at<cv::Vec3b>(0, 0)[2], 255);
        EXPECT_EQ(pair->right.image.at<cv::Vec3b>(0, 0)[0], 255);
    }
    // Half the period the pairer measured (an average of either side's intervals, so never
    // beyond the largest), or half the nominal one before it measured one: 25 ms, unless a
    // loaded machine made a replay skip frames.
    const auto bound =
        std::max({std::chrono::nanoseconds(50ms), lc.largestInterval(), rc.largestInterval()}) / 2;
    stereo.stop();
    for (std::size_t i = 0; i < skews.size(); ++i)
        EXPECT_LE(skews[i], bound) << "pair " << i;
    fs::remove_all(dir);
}

} // namespace
} // namespace rangefinder::drivers
