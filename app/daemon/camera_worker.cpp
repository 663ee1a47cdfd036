// SPDX-License-Identifier: Apache-2.0
// The capture thread and its hand-over to the event loop through an eventfd.
#include "app/daemon/camera_worker.h"

#include <cerrno>

#include <sys/eventfd.h>
#include <unistd.h>

#include "base/core/errno_text.h"
#include "base/log/log.h"
#include "drivers/camera/frame_convert.h"

namespace rangefinder::daemon {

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
}

tl::expected<void, std::string> CameraWorker::run() {
    const int fd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    if (fd < 0)
        return tl::unexpected(std::string("eventfd: ") + core::errnoText(errno));
    eventFd_ = drivers::UniqueFd(drivers::Sys::real(), fd);
    heartbeat_ = core::monotonicNow();
    thread_ = std::jthread([this](const std::stop_token& stop) { loop(stop); });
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
    [[maybe_unused]] const ssize_t n = ::read(eventFd_.get(), &count, sizeof count);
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
        if (events_.size() >= settings_.maxWaiting)
            events_.pop_front();
        events_.push_back(std::move(event));
    }
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(eventFd_.get(), &one, sizeof one);
}

void CameraWorker::lose(core::Side side, const std::string& why) {
    bool& lost = lost_[core::indexOf(side)];
    if (lost)
        return;
    lost = true;
    log::get(log::Category::Camera)->error("{} camera lost: {}", core::toString(side), why);
    post(CameraLost{side, why});
}

void CameraWorker::back(core::Side side) {
    bool& lost = lost_[core::indexOf(side)];
    if (!lost)
        return;
    lost = false;
    log::get(log::Category::Camera)->info("{} camera is back", core::toString(side));
    post(CameraBack{side});
}

void CameraWorker::loop(const std::stop_token& stop) {
    ranging::PairMeter meter(model_, settings_.vision);
    lastPair_ = core::monotonicNow();
    while (!stop.stop_requested()) {
        heartbeat_ = core::monotonicNow();
        if (waitForWork(stop))
            capture(meter);
    }
}

// Starts or stops the cameras as asked; false when there is nothing to capture this round.
bool CameraWorker::waitForWork(const std::stop_token& stop) {
    auto logger = log::get(log::Category::Camera);
    bool want;
    {
        std::unique_lock lock(mutex_);
        want = wantStreaming_;
        if (!want && !stereo_->running()) {
            wake_.wait_for(lock, stop, std::chrono::milliseconds(500),
                           [this] { return wantStreaming_; });
            return false;
        }
    }
    if (!want) {
        stereo_->stop();
        logger->info("cameras stopped (idle)");
        return false;
    }
    if (!stereo_->running()) {
        // The capture threads run even when a camera failed to open: that side then
        // reports itself lost and is retried like an unplugged one.
        if (auto r = stereo_->start(); !r)
            logger->warn("starting the cameras: {}", r.error().message);
        else
            logger->info("cameras streaming");
        lastPair_ = core::monotonicNow();
    }
    return true;
}

void CameraWorker::capture(ranging::PairMeter& meter) {
    auto pair = stereo_->next(std::chrono::milliseconds(200));
    if (!pair) {
        failed(pair.error());
        return;
    }
    lastPair_ = core::monotonicNow();
    back(core::Side::Left);
    back(core::Side::Right);
    post(sample(*pair, meter));
}

void CameraWorker::failed(const drivers::StereoError& e) {
    if (e.kind == drivers::FrameErrorKind::Lost) {
        if (e.side)
            lose(*e.side, e.message);
        else {
            lose(core::Side::Left, e.message);
            lose(core::Side::Right, e.message);
        }
    } else if (e.side && core::monotonicNow() - lastPair_ > settings_.silentIsLost) {
        lose(*e.side, "no frames for " + std::to_string(settings_.silentIsLost.count()) +
                          " ms: " + e.message);
    }
}

appliance::Sample CameraWorker::sample(const drivers::StereoFrame& pair,
                                       ranging::PairMeter& meter) const {
    const drivers::Frame& l = pair.left;
    const drivers::Frame& r = pair.right;
    appliance::Sample s;
    s.pair = meter.measure(l.image, l.format, r.image, r.format);
    s.time = std::max(l.time, r.time);
    s.skew = pair.skew < core::Time(0) ? -pair.skew : pair.skew;
    if (settings_.keepFrames)
        s.frames = std::make_shared<appliance::StereoFrames>(
            appliance::StereoFrames{drivers::toBgr(l), drivers::toBgr(r)});
    return s;
}

} // namespace rangefinder::daemon
