// SPDX-License-Identifier: Apache-2.0
// The capture thread and its hand-over to the event loop through an eventfd.
#include "app/daemon/camera_worker.h"

#include <cerrno>
#include <cstring>

#include <sys/eventfd.h>
#include <unistd.h>

#include "app/log/log.h"
#include "app/ranging/reading.h"
#include "app/vision/target.h"
#include "drivers/camera/frame_convert.h"

namespace rangefinder::daemon {
namespace {

std::chrono::nanoseconds steadyNow() {
    return std::chrono::steady_clock::now().time_since_epoch();
}

vision::PixelFormat pixelFormat(drivers::PixelFormat f) {
    return f == drivers::PixelFormat::Yuyv ? vision::PixelFormat::Yuyv : vision::PixelFormat::Bgr;
}

appliance::Side sideOf(drivers::Side s) {
    return s == drivers::Side::Left ? appliance::Side::Left : appliance::Side::Right;
}

} // namespace

CameraWorker::CameraWorker(std::unique_ptr<drivers::StereoSource> stereo,
                           const ranging::DistanceModel& model, WorkerSettings settings)
    : stereo_(std::move(stereo)), model_(model), settings_(settings) {}

CameraWorker::~CameraWorker() {
    if (thread_.joinable()) {
        thread_.request_stop();
        wake_.notify_all();
        thread_.join();
    }
    if (stereo_)
        stereo_->stop();
    if (eventFd_ >= 0)
        ::close(eventFd_);
}

tl::expected<void, std::string> CameraWorker::run() {
    eventFd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    if (eventFd_ < 0)
        return tl::unexpected(std::string("eventfd: ") + std::strerror(errno));
    heartbeat_ = steadyNow();
    thread_ = std::jthread([this](std::stop_token stop) { loop(stop); });
    return {};
}

void CameraWorker::start() {
    std::lock_guard lock(mutex_);
    wantStreaming_ = true;
    wake_.notify_all();
}

void CameraWorker::stop() {
    std::lock_guard lock(mutex_);
    wantStreaming_ = false;
    wake_.notify_all();
}

std::vector<CameraEvent> CameraWorker::drain() {
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(eventFd_, &count, sizeof count);
    std::lock_guard lock(mutex_);
    std::vector<CameraEvent> out(std::make_move_iterator(events_.begin()),
                                 std::make_move_iterator(events_.end()));
    events_.clear();
    return out;
}

void CameraWorker::post(CameraEvent event) {
    {
        std::lock_guard lock(mutex_);
        // A loop that stopped reading must not make the thread eat the memory.
        if (events_.size() > 256)
            events_.pop_front();
        events_.push_back(std::move(event));
    }
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(eventFd_, &one, sizeof one);
}

void CameraWorker::lose(appliance::Side side, const std::string& why) {
    const int i = side == appliance::Side::Left ? 0 : 1;
    if (lost_[i])
        return;
    lost_[i] = true;
    log::get("Camera")->error("{} camera lost: {}", i == 0 ? "left" : "right", why);
    post(CameraLost{side, why});
}

void CameraWorker::back(appliance::Side side) {
    const int i = side == appliance::Side::Left ? 0 : 1;
    if (!lost_[i])
        return;
    lost_[i] = false;
    log::get("Camera")->info("{} camera is back", i == 0 ? "left" : "right");
    post(CameraBack{side});
}

void CameraWorker::loop(std::stop_token stop) {
    auto logger = log::get("Camera");
    vision::TargetDetector left(settings_.vision), right(settings_.vision);
    std::chrono::nanoseconds lastPair = steadyNow();
    while (!stop.stop_requested()) {
        heartbeat_ = steadyNow();
        bool want;
        {
            std::unique_lock lock(mutex_);
            want = wantStreaming_;
            if (!want && !stereo_->running()) {
                wake_.wait_for(lock, stop, std::chrono::milliseconds(500),
                               [this] { return wantStreaming_; });
                continue;
            }
        }
        if (!want) {
            stereo_->stop();
            logger->info("cameras stopped (idle)");
            continue;
        }
        if (!stereo_->running()) {
            // The capture threads run even when a camera failed to open: that side then
            // reports itself lost below and is retried like an unplugged one.
            if (auto r = stereo_->start(); !r)
                logger->warn("starting the cameras: {}", r.error().message);
            else
                logger->info("cameras streaming");
            lastPair = steadyNow();
        }
        auto pair = stereo_->next(std::chrono::milliseconds(200));
        if (!pair) {
            const drivers::StereoError& e = pair.error();
            if (e.kind == drivers::FrameErrorKind::Lost) {
                if (e.side)
                    lose(sideOf(*e.side), e.message);
                else {
                    lose(appliance::Side::Left, e.message);
                    lose(appliance::Side::Right, e.message);
                }
            } else if (steadyNow() - lastPair > settings_.silentIsLost) {
                const std::string why = "no frames for " +
                                        std::to_string(settings_.silentIsLost.count()) +
                                        " ms: " + e.message;
                if (e.side)
                    lose(sideOf(*e.side), why);
            }
            continue;
        }
        lastPair = steadyNow();
        back(appliance::Side::Left);
        back(appliance::Side::Right);
        appliance::Sample sample;
        const drivers::Frame& l = pair->left;
        const drivers::Frame& r = pair->right;
        sample.pair = ranging::measurePair(left.detect(l.image, pixelFormat(l.format)),
                                           right.detect(r.image, pixelFormat(r.format)), model_);
        sample.time = std::max(l.time, r.time);
        sample.skew = pair->skew < std::chrono::nanoseconds(0) ? -pair->skew : pair->skew;
        if (settings_.keepFrames)
            sample.frames = std::make_shared<appliance::StereoFrames>(
                appliance::StereoFrames{drivers::toBgr(l), drivers::toBgr(r)});
        post(std::move(sample));
    }
}

} // namespace rangefinder::daemon
